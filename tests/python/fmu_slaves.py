"""FMUs unpacked and driven through fmpy's low-level FMU2Slave, shared by the tests of
the C interface (test_fmi_robustness.py, test_airway_fmi.py, test_hardening.py) and by
voice.py's coupled runs."""
import os

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


def unpack(name, directory):
    """(unzip directory, model description) of fmus/<name>.fmu."""
    d = extract(os.path.join(ROOT, 'fmus', f'{name}.fmu'), unzipdir=str(directory))
    return d, read_model_description(d)


def slave(unpacked, instantiate=True, instance_name='test', **kw):
    """An FMU2Slave of an unpacked FMU and its value references by name."""
    d, md = unpacked
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=instance_name, **kw)
    if instantiate:
        s.instantiate()
    return s, {v.name: v.valueReference for v in md.modelVariables}


def _initializing(unpacked, reals=None, strings=None, booleans=None, integers=None):
    """An instance in initialization mode with these values set."""
    s, vr = slave(unpacked)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for values, setter in ((reals, s.setReal), (strings, s.setString), (booleans, s.setBoolean),
                           (integers, s.setInteger)):
        for k, v in (values or {}).items():
            setter([vr[k]], [v])
    return s, vr


def started(unpacked, reals=None, strings=None, booleans=None):
    """An instance through setup and initialization, with values set in initialization mode."""
    s, vr = _initializing(unpacked, reals, strings, booleans)
    s.exitInitializationMode()
    return s, vr


def refused_at_initialization(unpacked, **values):
    """The status of fmi2ExitInitializationMode, which must fail, with `values`
    (reals=, strings=, booleans=, integers=: dicts by name) set in initialization
    mode; the instance is freed."""
    s, _ = _initializing(unpacked, **values)
    try:
        return status_of(s.exitInitializationMode)
    finally:
        s.freeInstance()


def status_of(call):
    """The status of a call that must fail (fmpy raises above fmi2Warning)."""
    import pytest  # only the tests need it; voice.py's scripts do not
    with pytest.raises(FMICallException) as e:
        call()
    return e.value.status


def continued_from_serialized(a, b, outs, start, count, h=1e-3):
    """Steps instance `a` to `start` × h, serializes its state, steps it `count` more
    times; restores the bytes into the fresh instance `b` (initialized with the same
    parameters) and steps it the same. Returns both lists of `outs` values, and frees
    both instances."""
    for k in range(start):
        a.doStep(k * h, h)
    blob = a.serializeFMUstate(a.getFMUstate())
    ref = []
    for k in range(start, start + count):
        a.doStep(k * h, h)
        ref.append(a.getReal(outs))
    b.setFMUstate(b.deSerializeFMUstate(blob))
    got = []
    for k in range(start, start + count):
        b.doStep(k * h, h)
        got.append(b.getReal(outs))
    a.freeInstance()
    b.freeInstance()
    return ref, got


def collect_log():
    """(messages, logger): a logger callback for fmpy that keeps every message as
    (status, category, text)."""
    messages = []

    def logger(env, instance, status, category, message):
        messages.append((status, (category or b'').decode(), (message or b'').decode()))
    return messages, logger
