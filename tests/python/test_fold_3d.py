"""The 3D fold in time (model_dim = 3) through the FMU: Co-Simulation in FMPy gives
the CLI's run bit for bit, phonates, continues bit-identically from a serialized
state, and the combinations it does not support are refused with a message.
Its accuracy against the full-order 3D fold and the 2D section is a study
(tests/python/fold_3d_study.py, README: The 3D fold in time), not a test: a
full-order 3D run of 0.5 s takes minutes."""
import subprocess

import fmpy
import numpy as np
import pytest

import fmu_slaves
from analysis import source_metrics

# The reduced 3D fold at the section size of the modal study (0.45 mm, z 1 mm).
SETTINGS = {'model_dim': 3, 'mesh_size': 4.5e-4, 'reduction': 1, 'n_modes': 40}


@pytest.fixture(scope='module')
def run_3d(fmu_path):
    return fmpy.simulate_fmu(fmu_path, stop_time=0.2, output_interval=1e-4,
                             start_values={'p_sub': 800.0, **SETTINGS})


def cli_run(cli_path, out, stop, settings):
    """`vocalfold simulate` at 800 Pa with `settings`, read back from its CSV."""
    args = [cli_path, 'simulate', '--stop-time', str(stop), '--step', '1e-4', '--p-sub', '800',
            '--out', str(out), '--quiet']
    for k, v in settings.items():
        args += ['--set', f'{k}={v}']
    subprocess.run(args, check=True)
    return np.genfromtxt(out, delimiter=',', names=True, deletechars='')


def test_the_3d_fold_co_simulates_through_fmpy_as_the_cli_runs_it(run_3d, cli_path, tmp_path):
    cli = cli_run(cli_path, tmp_path / 'cli3d.csv', 0.2, SETTINGS)
    assert len(cli) == len(run_3d)
    for name in run_3d.dtype.names:
        np.testing.assert_array_equal(cli[name], run_3d[name].astype(np.float64), err_msg=name)
    # And it is the 3D fold: the 2D section with the same settings runs otherwise.
    section = cli_run(cli_path, tmp_path / 'cli2d.csv', 0.01, dict(SETTINGS, model_dim=2))
    assert not np.allclose(section['Q'][1:], cli['Q'][1:len(section)], rtol=0.01)


def test_the_3d_fold_phonates(run_3d):
    m = source_metrics(run_3d, 0.1)
    # Self-sustained: at least 10 cycles in 0.1 s, the glottis opening and the flow
    # swinging by more than half its mean (a physiological AC/mean of 1-3).
    assert m['cycles'] >= 10, m
    assert m['ac_flow_cm3_s'] > 0.5 * m['mean_flow_cm3_s'], m
    assert np.all(np.isfinite(run_3d['Q']))


def coarse_3d_instance(unpacked):
    """A Co-Simulation instance of a coarse reduced 3D fold, initialized at 800 Pa."""
    s, vr = fmu_slaves.slave(unpacked)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr['model_dim'], vr['reduction'], vr['n_modes']], [3, 1, 20])
    s.setReal([vr['mesh_size'], vr['z_size'], vr['p_sub']], [9e-4, 2e-3, 800.0])
    s.exitInitializationMode()
    return s, vr


def test_a_3d_state_restored_into_a_fresh_instance_continues_bit_identically(fmu_path, tmp_path):
    unpacked = fmu_slaves.unpack('VocalFold', tmp_path)
    a, vr = coarse_3d_instance(unpacked)
    b, _ = coarse_3d_instance(unpacked)
    outs = [vr['Q'], vr['right.probe_uy'], vr['contact_force']]
    ref, got = fmu_slaves.continued_from_serialized(a, b, outs, 10, 5)
    assert got == ref


def refusal_messages(fmu_path, fmi_type, start_values):
    """The error messages of a run that must be refused at initialization."""
    messages, logger = fmu_slaves.collect_log()
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmpy.simulate_fmu(fmu_path, fmi_type=fmi_type, stop_time=0.01, start_values=start_values,
                          logger=logger)
    return [m for status, _, m in messages if status >= 3]


def test_large_deformation_with_the_3d_fold_is_refused(fmu_path):
    # The coronal-plane large-strain law is the 2D section's.
    errors = refusal_messages(fmu_path, 'CoSimulation', {'model_dim': 3, 'large_deformation': True})
    assert any('large_deformation = true needs the 2D section' in m for m in errors), errors


def test_model_exchange_refuses_the_3d_fold(fmu_path):
    # Model Exchange declares the 2D reduced fold's states; the 3D basis is larger.
    errors = refusal_messages(fmu_path, 'ModelExchange', {'model_dim': 3})
    assert any('model_dim = 3 runs in Co-Simulation only' in m for m in errors), errors
