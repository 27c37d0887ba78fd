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


# fmpy formats the FMU's variadic log messages with one native proxy whose target
# is a process-wide global: every call that passes its own logger (simulate_fmu's
# `logger=`, custom callbacks) re-points it, and once that logger is garbage the
# next FMU message, even through fmpy's default callbacks, jumps to freed memory.
# After each test the target goes back to a logger that lives as long as the process.
_PERSISTENT_LOGGER = None


@pytest.fixture(autouse=True)
def restore_fmpy_logger_proxy():
    yield
    global _PERSISTENT_LOGGER
    from ctypes import byref
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
    from fmpy.logging import addLoggerProxy
    if _PERSISTENT_LOGGER is None:
        _PERSISTENT_LOGGER = fmi2CallbackLoggerTYPE(printLogMessage)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _PERSISTENT_LOGGER
    addLoggerProxy(byref(callbacks))
