import os
import sys
import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
sys.path.insert(0, os.path.dirname(__file__))


@pytest.fixture(scope='session')
def fmu_path():
    path = os.path.join(ROOT, 'fmus', 'VocalFold.fmu')
    if not os.path.exists(path):
        pytest.fail(f'{path} does not exist: run "bash .ci/setup" (cargo build --release && vocalfold package) first')
    return path


@pytest.fixture(scope='session')
def cli_path():
    return os.path.join(ROOT, 'target', 'release', 'vocalfold')


@pytest.fixture(scope='session')
def default_run(fmu_path):
    """One 0.3 s co-simulation at P_sub = 800 Pa, shared by the tests that read it."""
    import fmpy
    return fmpy.simulate_fmu(fmu_path, stop_time=0.3, output_interval=1e-4, start_values={'p_sub': 800.0})
