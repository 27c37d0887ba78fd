"""Co-simulation through FMPy: self-oscillation at 800 Pa, decay below onset, response to
inputs. Ranges are physiological (PARAMETERS.md "Checks with known answers")."""
import numpy as np
import fmpy
import pytest

from analysis import fundamental_frequency, peak_to_peak, window


def test_self_oscillates_at_800_pa_with_physiological_f0_flow_and_amplitude(default_run):
    late = window(default_run, 0.15)
    f0 = fundamental_frequency(late['time'], late['right.probe_uy'])
    mean_flow = np.mean(late['Q']) * 1e6   # cm³/s
    amplitude = peak_to_peak(late['right.probe_uy']) * 1e3  # mm
    assert 80.0 <= f0 <= 300.0, f0
    assert 50.0 <= mean_flow <= 500.0, mean_flow
    assert 0.1 <= amplitude <= 2.0, amplitude
    # A limit cycle, not a decaying transient: the late amplitude holds up.
    last = window(default_run, 0.25)
    assert peak_to_peak(last['right.probe_uy']) > 0.5 * peak_to_peak(late['right.probe_uy'])


def test_symmetric_pair_moves_symmetrically(default_run):
    assert np.allclose(default_run['left.probe_uy'], default_run['right.probe_uy'], rtol=0, atol=1e-12)


def test_motion_decays_well_below_onset(fmu_path):
    r = fmpy.simulate_fmu(fmu_path, stop_time=0.3, output_interval=1e-4, start_values={'p_sub': 100.0})
    early = peak_to_peak(window(r, 0.0, 0.05)['right.probe_uy'])
    late = peak_to_peak(window(r, 0.25)['right.probe_uy'])
    assert early > 0
    assert late < 0.05 * early, (early, late)
    assert np.all(r['Q'] >= 0)


def test_pressure_step_given_as_input_changes_the_flow(fmu_path):
    signal = np.array([(0.0, 300.0), (0.05, 300.0), (0.05, 1000.0), (0.1, 1000.0)],
                      dtype=[('time', np.float64), ('p_sub', np.float64)])
    r = fmpy.simulate_fmu(fmu_path, stop_time=0.1, output_interval=1e-4, input=signal)
    before = np.mean(window(r, 0.03, 0.05)['Q'])
    after = np.mean(window(r, 0.08, 0.1)['Q'])
    assert after > 1.3 * before, (before, after)


def test_nan_input_is_an_error_that_fmpy_reports(fmu_path):
    signal = np.array([(0.0, 800.0), (0.01, 800.0), (0.01, np.nan), (0.02, np.nan)],
                      dtype=[('time', np.float64), ('p_sub', np.float64)])
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmpy.simulate_fmu(fmu_path, stop_time=0.02, output_interval=1e-4, input=signal)
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmpy.simulate_fmu(fmu_path, stop_time=0.01, start_values={'p_sub': float('inf')})


def test_out_of_range_parameter_is_an_error(fmu_path):
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmpy.simulate_fmu(fmu_path, stop_time=0.01, start_values={'gamma_sep': 0.2})


def test_two_runs_with_the_same_inputs_are_identical(fmu_path, default_run):
    again = fmpy.simulate_fmu(fmu_path, stop_time=0.3, output_interval=1e-4, start_values={'p_sub': 800.0})
    for name in default_run.dtype.names:
        assert np.array_equal(default_run[name], again[name]), name


def collect_log():
    messages = []

    def logger(env, instance, status, category, message):
        messages.append((status, (category or b'').decode(), (message or b'').decode()))
    return messages, logger


def test_errors_reach_the_importer_through_its_logger(fmu_path):
    messages, logger = collect_log()
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmpy.simulate_fmu(fmu_path, stop_time=0.01, start_values={'p_sub': float('nan')}, logger=logger)
    assert any(s == 3 and c == 'logStatusError' and 'p_sub = NaN' in m for s, c, m in messages), messages


def test_a_numerical_blow_up_is_an_error_with_its_time_and_place(fmu_path):
    # 10 kPa is over ten times phonation pressure: the linear folds leave their range.
    messages, logger = collect_log()
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmpy.simulate_fmu(fmu_path, stop_time=0.05, output_interval=1e-4, start_values={'p_sub': 1e4}, logger=logger)
    assert any('blew up at t =' in m and 'the state at t =' in m for _, _, m in messages), messages


def test_an_asymmetric_pair_moves_asymmetrically(fmu_path):
    # A stiffer right fold (each fold has its own matrices and factor).
    r = fmpy.simulate_fmu(fmu_path, stop_time=0.05, output_interval=1e-4,
                          start_values={'right.stiffness_factor': 1.5})
    left, right = r['left.probe_uy'], r['right.probe_uy']
    assert np.all(np.isfinite(left)) and np.all(np.isfinite(right))
    assert np.max(np.abs(left - right)) > 0.05 * np.max(np.abs(left))
    # The softer fold is pushed further open on average.
    assert np.mean(left) > np.mean(right)
