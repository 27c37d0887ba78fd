"""The lower-constriction source (source_presets.LOWER_CONSTRICTION; README, Calibration,
"A source on the fold's low modes"): issue 6's targets for the default model, asserted
for this opt-in set, which the default does not yet use. Its misses are strict xfails.
Every figure over the last 0.3 s of a 0.5 s run (the cycle has settled by 0.2 s: at
800 Pa the same measures over 0.6-1.0 s of a 1 s run agree to 0.01 %)."""
import subprocess
from concurrent.futures import ThreadPoolExecutor

import fmpy
import numpy as np
import pytest

from analysis import source_metrics
from source_presets import LOWER_CONSTRICTION, cli_settings


@pytest.fixture(scope='module')
def at_800(fmu_path):
    r = fmpy.simulate_fmu(fmu_path, stop_time=0.5, output_interval=1e-4,
                          start_values=dict(LOWER_CONSTRICTION, p_sub=800.0))
    return source_metrics(r, 0.2)


def cli_runs(cli_path, tmp_path, cases):
    """The preset with each case's extra settings, two CLI runs at a time: metrics, or
    the error the run ended with."""
    def one(i_case):
        i, extra = i_case
        out = tmp_path / f'case{i}.csv'
        args = [cli_path, 'simulate', '--quiet', '--stop-time', '0.5', '--out', str(out),
                *cli_settings(LOWER_CONSTRICTION)]
        for name, value in extra.items():
            args += ['--set', f'{name}={value}']
        p = subprocess.run(args, capture_output=True, text=True, timeout=600)
        if p.returncode != 0:
            return {'error': p.stderr.strip()}
        return source_metrics(np.genfromtxt(out, delimiter=',', names=True, deletechars=''), 0.2)
    with ThreadPoolExecutor(2) as pool:
        return list(pool.map(one, enumerate(cases)))


def test_at_800_pa_the_source_is_an_adult_male_one(at_800):
    # Issue 6's ranges at 800 Pa without a tract, each as the issue states it.
    m = at_800
    print({k: round(v, 3) for k, v in m.items()})
    assert 100.0 <= m['F0_Hz'] <= 150.0
    assert 100.0 <= m['mean_flow_cm3_s'] <= 300.0
    assert 200.0 <= m['ac_flow_cm3_s'] <= 500.0
    assert 150.0 <= m['mfdr_L_s2'] <= 700.0
    assert m['pulses_per_cycle'] == 1.0
    assert m['jitter'] < 0.01
    assert 0.3 <= m['probe_p2p_mm'] <= 1.5


@pytest.mark.xfail(strict=True, reason='the glottis closes only in its middle (at most 25 % of '
                   'its length, 2.7 % on average): the fixed ends keep the 0.1 mm rest gap, so '
                   'every slice is never closed at once (README)')
def test_at_800_pa_the_closed_quotient_is_a_male_one(at_800):
    assert 0.2 <= at_800['closed_quotient'] <= 0.5


@pytest.fixture(scope='module')
def pressures(cli_path, tmp_path_factory):
    ps = [200.0, 600.0, 1500.0, 2000.0]
    return dict(zip(ps, cli_runs(cli_path, tmp_path_factory.mktemp('p'), [{'p_sub': p} for p in ps])))


def test_the_onset_lies_between_200_and_600_pa_and_the_source_lives_to_2_kpa(pressures, at_800):
    # Issue 6: onset 200-600 Pa, mean flow rising, no blow-up to 2 kPa.
    print({p: {k: round(m[k], 2) for k in ('F0_Hz', 'mean_flow_cm3_s', 'ac_flow_cm3_s')}
           if 'error' not in m else m for p, m in pressures.items()})
    assert all('error' not in m for m in pressures.values())
    assert pressures[200.0]['ac_flow_cm3_s'] < 1.0  # at rest: a steady leak, no cycle
    assert pressures[600.0]['ac_flow_cm3_s'] > 100.0 and pressures[600.0]['pulses_per_cycle'] == 1.0
    flows = [pressures[600.0], at_800, pressures[1500.0], pressures[2000.0]]
    assert all(a['mean_flow_cm3_s'] < b['mean_flow_cm3_s'] for a, b in zip(flows, flows[1:]))
    assert all(m['jitter'] < 0.01 for m in flows)


def test_the_pitch_rises_with_pressure(pressures, at_800):
    # The sign of the excised larynges' pitch-pressure relation (thesis ref. 45).
    assert pressures[600.0]['F0_Hz'] < at_800['F0_Hz'] < pressures[1500.0]['F0_Hz']


@pytest.mark.xfail(strict=True, reason='the pitch rises by about 0.2 Hz/cmH2O from 600 to 1500 Pa, '
                   'a tenth of the 2-6 of excised larynges (README)')
def test_the_pitch_rises_by_2_to_6_hz_per_cmh2o(pressures):
    slope = (pressures[1500.0]['F0_Hz'] - pressures[600.0]['F0_Hz']) / ((1500.0 - 600.0) / 98.0665)
    assert 2.0 <= slope <= 6.0


def test_either_fold_softer_by_half_or_twice_as_stiff_phonates(cli_path, tmp_path):
    # Issue 6: a stiffness_factor of 0.5-2 on either fold at 800 Pa without a blow-up.
    # The asymmetric cycles need not be regular (a softer right fold: jitter 6.6 % over
    # 0.2-0.5 s, 0.3 % over 0.6-1.0 s), so they are asked to phonate, not to be regular.
    cases = [{'p_sub': 800.0, f'{side}.stiffness_factor': s} for side in ('left', 'right') for s in (0.5, 2.0)]
    runs = cli_runs(cli_path, tmp_path, cases)
    print([{k: round(m[k], 3) for k in ('F0_Hz', 'ac_flow_cm3_s', 'jitter')} if 'error' not in m else m for m in runs])
    assert all('error' not in m and m['ac_flow_cm3_s'] > 100.0 for m in runs)
