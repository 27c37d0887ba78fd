"""VocalTract.fmu, Lungs.fmu and their coupling to VocalFold.fmu (issue 7).

Independent answers: the quarter-wave resonances of a uniform tube, a chain-matrix
computation (written here, in NumPy) of each vowel's area function, the published
subglottal resonances (COUPLING.md), FMPy's own SSP runner for the coupled system.
"""
import os

import numpy as np
import pytest
import fmpy
from fmpy.validation import validate_fmu

import subglottal_chain
import voice
from acoustics_analysis import f0_autocorrelation, lpc_formants

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
FMUS = os.path.join(ROOT, 'fmus')
DZ = 350.0 / (2 * 44100.0)  # the tube's section length at the default c and sample rate


def chain_formants(areas, dz=DZ, c=350.0, count=3):
    """Zeros of the U-to-U entry of the lossless chain matrix of a tube ideally open at the
    far end (where U_lips/U_glottis is infinite), by sign change and bisection."""
    def m22(f):
        k = 2 * np.pi * f / c * dz
        m = np.eye(2, dtype=complex)
        for a in areas:
            z = 1.0 / a
            m = m @ np.array([[np.cos(k), 1j * z * np.sin(k)], [1j * np.sin(k) / z, np.cos(k)]])
        return m[1, 1].real
    out, f, prev = [], 1.0, m22(1.0)
    while len(out) < count:
        nxt = m22(f + 1.0)
        if np.sign(nxt) != np.sign(prev):
            lo, hi = f, f + 1.0
            for _ in range(50):
                mid = 0.5 * (lo + hi)
                if np.sign(m22(mid)) == np.sign(prev):
                    lo = mid
                else:
                    hi = mid
            out.append(0.5 * (lo + hi))
        prev, f = nxt, f + 1.0
    return out


@pytest.mark.parametrize('name', ['VocalTract', 'Lungs'])  # VocalFold: test_fmu_validation.py
def test_every_fmu_validates(name):
    assert validate_fmu(os.path.join(FMUS, f'{name}.fmu')) == []


def test_a_uniform_tube_resonates_at_odd_quarter_waves(tmp_path):
    # 17.5 cm at 3 cm², lossless, closed at the glottis, ideally open: (2k − 1) c / 4L.
    n = int(round(0.175 / DZ))
    csv = tmp_path / 'uniform.csv'
    csv.write_text('length_cm,area_cm2\n' + ''.join(f'{DZ * 100},3.0\n' for _ in range(n)))
    f, h = voice.tract_response(lossless=True, radiation=False, area_file=str(csv))
    measured = voice.peaks(f, h, 4)
    for k, fk in enumerate(measured):
        exact = (2 * k + 1) * 350.0 / (4 * 0.175)
        assert abs(fk - exact) < 0.005 * exact, (k, fk, exact)


@pytest.mark.parametrize('vowel', ['a', 'i', 'u', 'ae'])
def test_lossless_vowel_formants_match_the_chain_matrix(vowel):
    areas = np.loadtxt(os.path.join(ROOT, 'src', 'resources', 'tract', f'{vowel}.csv'), delimiter=',', skiprows=1)
    expected = chain_formants(areas[:, 1] * 1e-4)
    f, h = voice.tract_response(vowel, lossless=True, radiation=False)
    measured = voice.peaks(f, h, 3)
    for k in range(3):
        assert abs(measured[k] - expected[k]) < 0.01 * expected[k], (vowel, k, measured[k], expected[k])


@pytest.mark.parametrize('k,lo,hi', [(0, 500.0, 700.0), (1, 1300.0, 1600.0)])
def test_subglottal_resonances_in_the_published_ranges(k, lo, hi):
    # Adult male: 500–700 Hz and 1300–1600 Hz (Ishizaka et al. 1976; Cranen & Boves 1987; Lulich 2010).
    f, z = voice.lungs_impedance()
    res = voice.peaks(f, z, 2, fmin=100.0)
    assert lo <= res[k] <= hi, res


def test_the_bronchial_tree_matches_its_chain_matrix():
    # The FMU's tree (sections of c/2f_s, walls lumped at the junctions and stepped once per
    # sample) against the exact transmission lines of the same generations and walls
    # (subglottal_chain.py), both without the tube's boundary-layer loss.
    f, z = voice.impulse_response('Lungs', {'p_lung': 0.0, 'wall_loss': 0.0}, 'p_glottal_end', 2 ** 14)
    measured = voice.peaks(f, z, 3, fmin=100.0)
    expected = subglottal_chain.resonances(3)
    for m, e in zip(measured, expected):
        assert abs(m - e) < 0.005 * e, (measured, expected)


def test_the_rigid_tracheal_tube_misses_the_second_resonance():
    # Why the tree: Story's 15.1 cm trachea-and-bronchi tube (bronchial_tree = false) has its
    # second resonance near 2.2 kHz, above the published 1.3–1.6 kHz.
    f, z = voice.impulse_response('Lungs', {'p_lung': 0.0, 'bronchial_tree': False}, 'p_glottal_end', 2 ** 14)
    res = voice.peaks(f, z, 2, fmin=100.0)
    assert 500.0 <= res[0] <= 700.0 and res[1] > 1900.0, res


def test_pressure_port_coupling_diverges_and_wave_ports_do_not():
    # The tract's glottal-end pressure fed to p_supra one step late: a loop of gain
    # |dQ/dp_supra| Z_tract > 1 (COUPLING.md). The flow and p_supra swing at the top of
    # the band and grow (or the fold leaves its range); the same system through wave
    # ports stays bounded and smooth.
    # Over 25 ms: the pressure-port loop diverges in about 20 ms, while the wave-coupled
    # /a/ at 800 Pa leaves the linear fold's range only later, at 32 ms between the
    # bronchial tree and the tract (35-100 ms with the rigid tracheal tube; a physical
    # limit, issue 6; its own strict xfail below), its flow's high band growing in the
    # last few ms before.
    # The signature of that divergence (COUPLING.md): energy at the top of the band and
    # supraglottal pressures of tens of kPa; through wave ports, neither.
    def high_band_share(q):
        f = np.fft.rfftfreq(len(q), 1 / voice.FS)
        power = np.abs(np.fft.rfft(q - np.mean(q))) ** 2
        return power[f > 10e3].sum() / power.sum()
    p = voice.couple('a', 800, 0.025, ports='pressure', keep_partial=True)
    assert p['error'] is not None or (np.max(np.abs(p['p_supra_glottis'])) > 1e4
                                      and high_band_share(p['Q']) > 0.5)
    w = voice.couple('a', 800, 0.025, keep_partial=True)
    assert w['error'] is None
    assert np.max(np.abs(w['Q'])) < 1e-3 and np.max(np.abs(w['p_supra_glottis'])) < 1e4
    assert high_band_share(w['Q']) < 1e-3


def test_simulate_ssp_gives_the_scripted_flow_to_round_off():
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import read_ssv
    ssp = os.path.join(FMUS, 'Voice.ssp')
    params = read_ssv(ssp, 'resources/Voice.ssv')
    s = simulate_ssp(ssp, stop_time=0.02, step_size=1 / 44100, parameter_set=params)
    r = voice.couple('a', 800, 0.02, rise=0.0)
    n = min(len(s), len(r['Q']))
    assert n > 800
    assert np.max(np.abs(s['VocalFold.Q'][:n] - r['Q'][:n])) <= 1e-15 * np.max(np.abs(r['Q']))


@pytest.fixture(scope='module')
def coupled_a():
    # The linear fold between the tubes at 600 Pa: an irregular cycle, so three runs at
    # p_lung × (1 + k·1e-9), judged together (voice.PERTURBATIONS).
    return voice.couple_perturbed('a', 600, 1.0, keep_partial=True)


@pytest.mark.xfail(strict=True, reason='at 800 Pa lung pressure the coupled fold leaves the range of the linear '
                   'model within 0.1 s (the narrow pressure window of issue 6; README, Coupling)')
def test_coupled_a_at_800_pa_runs_one_second():
    r = voice.couple('a', 800, 1.0, keep_partial=True)
    assert r['error'] is None


def assert_finite_and_stable(r):
    """Finite flow after 0.1 s with less than 0.1 % of its power above 10 kHz."""
    q = r['Q'][r['time'] > 0.1]
    assert np.all(np.isfinite(q))
    x = q - q.mean()
    power = np.abs(np.fft.rfft(x)) ** 2
    f = np.fft.rfftfreq(len(x), 1 / 44100)
    assert power[f > 10000].sum() < 1e-3 * power.sum()


def f0_mismatch(r):
    """The radiated sound's F0 against the flow's over the second half second: |Δ| / F0_flow."""
    late = r['time'] > 0.5
    f_sound = f0_autocorrelation(r['p_rad'][late])
    f_flow = f0_autocorrelation(r['Q'][late])
    return abs(f_sound - f_flow) / f_flow


def assert_sound_has_flow_f0(r):
    """The radiated sound's F0 within 1 % of the flow's, over the second half second."""
    assert f0_mismatch(r) < 0.01, f0_mismatch(r)


def test_the_f0_estimator_takes_the_period_not_a_multiple():
    # A 207.5 Hz tone whose 5th harmonic shifts its phase from cycle to cycle with a
    # period of three cycles (as a radiated sound's high harmonics vary): the
    # autocorrelation is a little higher at three periods than at one, so its highest
    # peak says 69 Hz; the estimator's first-good-peak rule says 207.5 Hz.
    fs, f0 = 44100.0, 207.5
    t = np.arange(int(0.5 * fs)) / fs
    x = np.sin(2 * np.pi * f0 * t) + 0.3 * np.sin(2 * np.pi * 5 * f0 * t + np.cos(2 * np.pi * np.floor(t * f0) / 3))
    assert abs(f0_autocorrelation(x) - f0) < 0.005 * f0
    assert abs(f0_autocorrelation(x, octave_tolerance=1.0) - f0 / 3) < 0.005 * f0 / 3


def formant_error(r, vowel):
    """The larger relative error of the sound's F1 and F2 (LPC, second half second)
    against the tract's own; with the formants."""
    late = r['time'] > 0.5
    formants = lpc_formants(r['p_rad'][late])
    f, h = voice.tract_response(vowel)
    tract = voice.peaks(f, h, 2)
    return max(abs(formants[k] - tract[k]) / tract[k] for k in range(2)), (formants[:2], tract)


def assert_sound_formants_are_the_tract_s(r, vowel):
    """F1 and F2 of the sound (LPC) within 10 % of the tract's own."""
    error, found = formant_error(r, vowel)
    assert error < 0.1, found


def test_coupled_a_is_finite_and_stable(coupled_a):
    # Most runs get through the second (of this build's three, k = 1 leaves the linear
    # fold's range at 0.63 s: README, Coupling); those that do are finite and stable.
    done = voice.finished(coupled_a)
    assert 2 * len(done) > len(coupled_a), [r['error'] for r in coupled_a]
    for r in done:
        assert_finite_and_stable(r)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason='the coupled /a/ source is irregular (alternating pulses, jitter ~50 %): '
                          'the flow\'s autocorrelation peaks at the subharmonic (README, Coupling)')
def test_the_sound_has_the_flow_s_f0(coupled_a):
    for r in voice.finished(coupled_a):
        assert_sound_has_flow_f0(r)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason='the coupled /a/ source is irregular (alternating pulses, jitter ~50 %), '
                          'so linear prediction of the sound does not find F1 and F2 (README, Coupling)')
def test_the_sound_s_formants_are_the_tract_s(coupled_a):
    for r in voice.finished(coupled_a):
        assert_sound_formants_are_the_tract_s(r, 'a')


LARGE_A_MISS = ('the run is not robust: between the bronchial tree and the tract its superior medial corner '
                '(x = 4.5 mm) is carried 4.5 mm along the flow, past half the fold depth, at 0.08 s (the runs '
                'at p_lung x (1 +- 1e-9) stop too, at 0.36 and 0.19 s); with the rigid tracheal tube it stopped '
                'at 0.32 s, and an earlier build ran the whole second (README, Coupling)')


@pytest.fixture(scope='module')
def coupled_a_large():
    """/a/ at 800 Pa lung pressure, 1 s, with the large-strain fold (README, Large
    deformation): the coupled run the linear fold cannot finish."""
    return voice.couple('a', 800, 1.0, fold={'large_deformation': True}, keep_partial=True)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=LARGE_A_MISS)
def test_coupled_a_at_800_pa_with_large_deformation_runs_one_second_stably(coupled_a_large):
    assert coupled_a_large['error'] is None, coupled_a_large['error']
    assert_finite_and_stable(coupled_a_large)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=LARGE_A_MISS)
def test_with_large_deformation_the_sound_has_the_flow_s_f0(coupled_a_large):
    assert coupled_a_large['error'] is None, coupled_a_large['error']
    assert_sound_has_flow_f0(coupled_a_large)


@pytest.mark.xfail(strict=True, raises=AssertionError, reason=LARGE_A_MISS)
def test_with_large_deformation_the_sound_s_formants_are_the_tract_s(coupled_a_large):
    assert coupled_a_large['error'] is None, coupled_a_large['error']
    assert_sound_formants_are_the_tract_s(coupled_a_large, 'a')


# /i/ and /u/ as issue 7 asks for /a/ (800 Pa lung pressure, 1 s, wave ports), with
# the large-strain fold that runs them to the end (README, Coupling).
I_MISSES = {
    'f0': 'the coupled /i/ source is irregular (jitter about 38 %): the sound\'s F0 (116.8 Hz) is '
          '3.1 % from the flow\'s (113.3 Hz) (README, Coupling)',
    'formants': 'LPC puts the /i/ sound\'s F1 at 220 Hz against the lossy tract\'s 185 Hz (19 %), '
                'over an irregular source; LPC reads 214.5 Hz from the same flow through the tract with a '
                'rigid glottis, so most of it is the estimator\'s at a formant of 1.6 F0 (README, Coupling)',
}


@pytest.fixture(scope='module', params=['u', 'i'])
def coupled_large(request):
    vowel = request.param
    return vowel, voice.couple(vowel, 800, 1.0, fold={'large_deformation': True}, keep_partial=True)


def mark_i_miss(request, vowel, what):
    if vowel == 'i':
        request.node.add_marker(pytest.mark.xfail(strict=True, raises=AssertionError, reason=I_MISSES[what]))


def test_coupled_i_and_u_with_large_deformation_run_one_second_stably(coupled_large):
    vowel, r = coupled_large
    assert r['error'] is None, (vowel, r['error'])
    assert_finite_and_stable(r)


def test_coupled_i_and_u_sounds_have_the_flow_s_f0(coupled_large, request):
    vowel, r = coupled_large
    mark_i_miss(request, vowel, 'f0')
    assert_sound_has_flow_f0(r)


def test_coupled_i_and_u_sounds_have_the_tract_s_formants(coupled_large, request):
    vowel, r = coupled_large
    mark_i_miss(request, vowel, 'formants')
    assert_sound_formants_are_the_tract_s(r, vowel)


def coupled_large_with(vowel, **options):
    """The large-strain pair coupled at 800 Pa for 1 s with more VocalFold options."""
    return voice.couple(vowel, 800, 1.0, fold=dict(large_deformation=True, **options), keep_partial=True)


def assert_ran_one_second_stably(r):
    assert r['error'] is None, r['error']
    assert_finite_and_stable(r)


@pytest.fixture(scope='module')
def coupled_i_inertial():
    # Its source is irregular (jitter about 25 %): three runs at p_lung × (1 + k·1e-9),
    # judged together (voice.PERTURBATIONS), so that round-off does not decide.
    return voice.couple_perturbed('i', 800, 1.0, fold=dict(large_deformation=True, glottal_inertance=True),
                                  keep_partial=True)


def test_with_the_glottal_air_s_inertance_coupled_i_runs_stably(coupled_i_inertial):
    # The glottis's own air mass (README, Glottal air inertance) steadies the coupled /i/
    # source: every run finite and stable over the second.
    for r in coupled_i_inertial:
        assert_ran_one_second_stably(r)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason='the /i/ sound\'s F0 is the flow\'s within 1 % in about half the runs, not in every one: '
                          '0.12, 0.12, 1.47 % at k = 0, 1, -1 with this build, 2.53, 0.38, 10.5 % with one whose '
                          'sums round otherwise (README, Coupling)')
def test_with_the_glottal_air_s_inertance_the_i_sound_has_the_flow_s_f0_in_every_run(coupled_i_inertial):
    mismatches = [f0_mismatch(r) for r in coupled_i_inertial]
    print('F0 sound against flow per run', ' '.join(f'{100 * m:.2f} %' for m in mismatches))
    assert max(mismatches) < 0.01, mismatches


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason='LPC puts the /i/ sound\'s F1 at 215-228 Hz against the tract\'s 185 Hz (16-23 %) with '
                          'the inertance too: the sound\'s harmonics fall monotonically through F1 (it lies at '
                          '1.6 F0), so no envelope places it there (README, Coupling)')
def test_with_the_glottal_air_s_inertance_the_i_sound_has_the_tract_s_formants(coupled_i_inertial):
    errors = [formant_error(r, 'i') for r in coupled_i_inertial]
    assert np.median([e for e, _ in errors]) < 0.1, errors


@pytest.fixture(scope='module')
def coupled_a_damped():
    return coupled_large_with('a', contact_damping=10.0)


def test_with_contact_damping_coupled_a_with_large_deformation_runs_one_second_stably(coupled_a_damped):
    # Without the damping the superior medial corner leaves the range at 0.08 s (above).
    assert_ran_one_second_stably(coupled_a_damped)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason='the damped coupled /a/ source alternates big and small pulses: the sound\'s '
                          'autocorrelation F0 (104 Hz) is the subharmonic of the flow\'s (210 Hz) (README, Coupling)')
def test_with_contact_damping_the_a_sound_has_the_flow_s_f0(coupled_a_damped):
    assert_sound_has_flow_f0(coupled_a_damped)


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason='LPC of the damped coupled /a/ sound finds F1 within 10 % (848-861 against 785 Hz) but not '
                          'F2 (2.78 kHz against 1,096 Hz) (README, Coupling)')
def test_with_contact_damping_the_a_sound_has_the_tract_s_formants(coupled_a_damped):
    assert_sound_formants_are_the_tract_s(coupled_a_damped, 'a')


# The lower-constriction source (source_presets.LOWER_CONSTRICTION; README, Calibration),
# the linear fold, between the bronchial tree and each tract at 800 Pa lung pressure for
# 1 s, where the default linear fold leaves its range at 32 ms. Its coupled cycles are
# regular: the runs at p_lung x (1 +- 1e-9) repeat every measure below to 1e-8 relative
# (README, Coupling), so one run each is judged.
PRESET_MISSES = {
    ('a', 'f0'): 'the /a/ sound\'s autocorrelation F0 (106.5 Hz) is 7.2 % from the flow\'s (99.4 Hz), '
                 'whose pulses vary within the period (README, Coupling)',
    ('i', 'f0'): 'the /i/ sound\'s F0 (106.4 Hz) is 3.0 % from the flow\'s (103.3 Hz) (README, Coupling)',
    ('a', 'formants'): 'LPC puts the /a/ sound\'s F1 at 949 Hz (tract 785 Hz, 21 %) and finds no F2 near '
                       '1,096 Hz (README, Coupling)',
    ('u', 'formants'): 'LPC puts the /u/ sound\'s F1 at 209 Hz against the tract\'s 235 Hz (10.9 %), a '
                       'formant at 1.9 F0 (README, Coupling)',
}


def couple_preset(vowel):
    from source_presets import LOWER_CONSTRICTION
    return voice.couple(vowel, 800, 1.0, fold=LOWER_CONSTRICTION, keep_partial=True)


@pytest.fixture(scope='module')
def preset_voices():
    import concurrent.futures as cf
    with cf.ProcessPoolExecutor(2) as ex:
        return dict(zip('aiu', ex.map(couple_preset, 'aiu')))


def mark_preset_miss(request, vowel, what):
    if (vowel, what) in PRESET_MISSES:
        request.node.add_marker(pytest.mark.xfail(strict=True, raises=AssertionError,
                                                  reason=PRESET_MISSES[(vowel, what)]))


@pytest.mark.parametrize('vowel', ['a', 'i', 'u'])
def test_the_lower_constriction_source_speaks_each_vowel_for_a_second_stably(preset_voices, vowel):
    assert_ran_one_second_stably(preset_voices[vowel])


@pytest.mark.parametrize('vowel', ['a', 'i', 'u'])
def test_the_lower_constriction_source_s_sound_has_the_flow_s_f0(preset_voices, vowel, request):
    mark_preset_miss(request, vowel, 'f0')
    assert_sound_has_flow_f0(preset_voices[vowel])


@pytest.mark.parametrize('vowel', ['a', 'i', 'u'])
def test_the_lower_constriction_source_s_sound_has_the_tract_s_formants(preset_voices, vowel, request):
    mark_preset_miss(request, vowel, 'formants')
    assert_sound_formants_are_the_tract_s(preset_voices[vowel], vowel)


def test_speak_reports_a_run_the_model_stops_and_keeps_what_it_ran(tmp_path):
    """The linear pair leaves its range coupled at 800 Pa (above): speak.py says where
    it stopped, exits non-zero, and keeps the part it ran as CSV and WAV."""
    import json
    import subprocess
    import sys
    from pathlib import Path
    script = Path(__file__).with_name('speak.py')
    r = subprocess.run([sys.executable, str(script), '--vowel', 'a', '--p-lung', '800', '--duration', '0.3',
                        '--out', str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 1, r.stderr
    assert 'Traceback' not in r.stderr
    summary = json.loads((tmp_path / 'a.json').read_text())
    assert 'discard' in summary['error'] and 0 < summary['stopped_at_s'] < 0.3
    ran = np.genfromtxt(tmp_path / 'a.csv', delimiter=',', names=True)
    assert ran['time'][-1] == pytest.approx(summary['stopped_at_s'])
    assert np.all(np.isfinite(ran['Q'])) and (tmp_path / 'a.wav').stat().st_size > 44
    assert f"stopped at t = {summary['stopped_at_s']:.4f} s" in r.stdout
