"""`vocalfold simulate` runs the same model without FMI: its CSV equals the FMU's output."""
import subprocess

import numpy as np


def test_cli_output_equals_the_fmu_output(cli_path, default_run, tmp_path):
    out = tmp_path / 'cli.csv'
    subprocess.run([cli_path, 'simulate', '--stop-time', '0.3', '--step', '1e-4', '--p-sub', '800',
                    '--out', str(out), '--quiet'], check=True)
    cli = np.genfromtxt(out, delimiter=',', names=True, deletechars='')
    assert len(cli) == len(default_run)
    for name in default_run.dtype.names:
        np.testing.assert_array_equal(cli[name], default_run[name].astype(np.float64), err_msg=name)


def test_the_cli_slow_start_is_the_fmu_driven_by_a_ramped_input(cli_path, fmu_path, tmp_path):
    """`--p-sub-ramp T` sets p_sub = P t/T at the start of each communication step, as
    FMPy does with a ramp input signal (interpolated at each communication point): the two
    runs agree to round-off of the time points."""
    import fmpy
    stop, ramp, p = 0.03, 0.01, 800.0
    out = tmp_path / 'ramp.csv'
    subprocess.run([cli_path, 'simulate', '--stop-time', str(stop), '--p-sub', str(p), '--p-sub-ramp', str(ramp),
                    '--out', str(out), '--quiet'], check=True)
    cli = np.genfromtxt(out, delimiter=',', names=True, deletechars='')
    signal = np.array([(0.0, 0.0), (ramp, p), (stop, p)], dtype=[('time', float), ('p_sub', float)])
    fmu = fmpy.simulate_fmu(fmu_path, stop_time=stop, output_interval=1e-4, input=signal)
    assert len(cli) == len(fmu)
    # p_sub as the folds saw it over each step: the ramp's value at the step's start.
    t = cli['time']
    np.testing.assert_allclose(cli['p_sub_glottis'][1:], p * np.minimum(t[:-1] / ramp, 1.0), rtol=1e-9, atol=1e-9)
    for name in ('Q', 'A_min', 'left.probe_uy', 'p_sub_glottis'):
        scale = np.max(np.abs(fmu[name]))
        np.testing.assert_allclose(cli[name], fmu[name], rtol=0, atol=1e-7 * scale, err_msg=name)
