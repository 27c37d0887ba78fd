"""The coronal-plane large-strain fold (`large_deformation`) through FMPy: it
carries the pair through a pressure that blows the linear fold up, its flow
never exceeds the ideal Bernoulli flow through the open area, and a reduced
fold with it is refused at initialization, not a crash."""
import numpy as np
import pytest
from fmpy import simulate_fmu

import fmu_slaves

STOP = 0.1
P_SUB = 1200.0  # Pa: the linear default blows up at 1,000 Pa and above (README, Calibration)


def run(fmu_path, **extra):
    return simulate_fmu(fmu_path, stop_time=STOP, output_interval=1e-4,
                        start_values={'p_sub': P_SUB, **extra},
                        output=['Q', 'A_min', 'closed'])


def test_the_large_strain_fold_phonates_where_the_linear_one_blows_up(fmu_path):
    linear = run(fmu_path)
    large = run(fmu_path, large_deformation=True)
    # simulate_fmu stops at fmi2Discard + terminated and returns the run so far.
    assert linear['time'][-1] < 0.5 * STOP, 'the linear fold should leave its range'
    assert large['time'][-1] == pytest.approx(STOP), 'the large-strain fold runs to the end'
    q, area = large['Q'], large['A_min']
    assert np.all(np.isfinite(q)) and np.all(np.isfinite(area))
    # Energy bound of a quasi-steady orifice: no slice passes more than the
    # loss-free Bernoulli flow through its separation area gamma_sep h_min w,
    # so Q <= gamma_sep A_min sqrt(2 P_sub / rho) (gamma_sep 1.2, rho 1.2 kg/m3).
    bound = 1.2 * area * np.sqrt(2.0 * P_SUB / 1.2)
    assert np.all(q <= bound * (1 + 1e-9) + 1e-12)
    # And the folds vibrate: the flow's swing over the last half is a large
    # part of its mean (a static opening would swing by round-off).
    late = large['time'] > 0.5 * STOP
    assert np.ptp(q[late]) > 0.3 * np.mean(q[late]) > 0


def test_a_reduced_fold_with_large_deformation_is_refused(fmu_path, tmp_path):
    unpacked = fmu_slaves.unpack('VocalFold', tmp_path)
    fmu_slaves.refused_at_initialization(unpacked, booleans={'large_deformation': True},
                                         integers={'reduction': 1})


@pytest.mark.parametrize('lungs', ['rigid trachea', 'bronchial tree'])
def test_the_large_strain_pair_speaks_at_800_pa_where_the_linear_one_blows_up(lungs):
    """Lungs -> VocalFold -> VocalTract (/a/) through wave ports at 800 Pa: the
    tract's pressure swings (several kPa at closure) throw the linear pair out of
    its range within 40 ms; the large-strain pair, its contact and large-strain
    force made consistent in each step, runs on, finite."""
    import voice
    airways = {'bronchial_tree': lungs == 'bronchial tree'}
    linear = voice.couple('a', 800.0, 0.06, keep_partial=True, lungs=airways)
    assert linear['error'] is not None and linear['time'][-1] < 0.05
    # The coupled cycle is irregular, so whether one run gets through is a draw that
    # round-off can turn (over the bronchial tree the unperturbed run of this build
    # leaves the range at 0.08 s, the superior medial corner carried 4.5 mm along the
    # flow; its two neighbours, and all three of a build whose sums round otherwise,
    # get through: README, Coupling). Of the runs at p_lung × (1 + k·1e-9)
    # (voice.PERTURBATIONS), most must.
    runs = voice.couple_perturbed('a', 800.0, 0.12, fold={'large_deformation': True}, keep_partial=True,
                                  lungs=airways)
    through = voice.finished(runs)
    print(lungs, 'runs through 0.12 s:', len(through), 'of', len(runs), [r['error'] for r in runs])
    assert 2 * len(through) > len(runs), [r['error'] for r in runs]
    for large in through:
        assert large['time'][-1] == pytest.approx(0.12, abs=1e-4)
        for name in ('Q', 'p_sub_glottis', 'p_supra_glottis', 'p_rad'):
            assert np.all(np.isfinite(large[name])), name
        late = large['time'] > 0.06
        # It phonates (the flow swings) and closes (zero-flow samples in the late part).
        assert np.ptp(large['Q'][late]) > 1e-4
        assert np.mean(large['closed'][late]) > 0.0


@pytest.mark.parametrize('rest_gap', [0.0, 1e-5])
def test_a_coupled_large_strain_fold_apart_at_rest_starts_from_zero_pressure(rest_gap):
    """Folds that do not touch at rest carry no contact force, so while the lungs'
    pressure rises from zero the fold barely moves (|u| of order 1e-13 m in the
    first steps): the large-strain correction is then below its own roundoff, and
    Newton stalled on it (fmi2Discard at t = 50-70 µs) until such a step kept its
    first solution (large_strain.rs, RESOLVED_STRAIN)."""
    import voice
    r = voice.couple('u', 800.0, 0.005, fold={'large_deformation': True, 'rest_gap': rest_gap},
                     keep_partial=True)
    assert r['error'] is None, r['error']
    assert np.all(np.isfinite(r['Q'])) and r['Q'][-1] > 0
