"""FMU state serialization (fmi2SerializeFMUstate / fmi2DeSerializeFMUstate): a state
saved as bytes and restored into a fresh instance, even one with other parameters,
continues bit for bit; damaged, truncated or foreign bytes are refused with fmi2Error
and change nothing."""
import ctypes

import numpy as np
import pytest
from fmpy.fmi2 import fmi2FMUstate

import fmu_slaves
from fmpy.fmi1 import FMICallException

OUTS = ('Q', 'A_min', 'gap_min', 'left.probe_ux', 'right.probe_uy', 'contact_force')


@pytest.fixture(scope='module')
def unpacked(fmu_path, tmp_path_factory):
    return fmu_slaves.unpack('VocalFold', tmp_path_factory.mktemp('fmu'))


def run(s, vr, t, steps, h=1e-3):
    """Steps from t and returns the outputs after each step."""
    rows = []
    for k in range(steps):
        s.doStep(t + k * h, h)
        rows.append(s.getReal([vr[n] for n in OUTS]))
    return rows


def continued_in_a_fresh_instance(unpacked, a, vr, check):
    """Steps `a` 30 ms, serializes its state, steps it 20 ms more (the reference);
    restores the bytes into a fresh instance with default parameters, calls `check`
    on it, steps it the same 20 ms. Returns both runs' outputs; frees both instances."""
    run(a, vr, 0.0, 30)
    blob = a.serializeFMUstate(a.getFMUstate())
    reference = run(a, vr, 0.03, 20)
    b, _ = fmu_slaves.started(unpacked)
    state = b.deSerializeFMUstate(blob)
    b.setFMUstate(state)
    check(b)
    again = run(b, vr, 0.03, 20)
    b.freeFMUstate(state)
    a.freeInstance()
    b.freeInstance()
    return reference, again


def test_a_serialized_state_continues_bit_identically_in_a_fresh_instance(unpacked):
    # An asymmetric pair at phonation pressure, so the state is not a rest state.
    start = {'p_sub': 800.0, 'right.stiffness_factor': 1.2}
    a, vr = fmu_slaves.started(unpacked, reals=start)
    # The fresh instance takes the saved parameters too.
    check = lambda b: b.getReal([vr['right.stiffness_factor'], vr['p_sub']]) == [1.2, 800.0] or pytest.fail(
        'the saved parameters were not restored')
    reference, again = continued_in_a_fresh_instance(unpacked, a, vr, check)
    assert max(abs(r[0]) for r in reference) > 1e-5, 'the folds should be moving'
    assert again == reference


def test_serialized_bytes_are_a_function_of_the_state(unpacked):
    a, vr = fmu_slaves.started(unpacked, reals={'p_sub': 600.0})
    run(a, vr, 0.0, 5)
    one = a.serializeFMUstate(a.getFMUstate())
    two = a.serializeFMUstate(a.getFMUstate())
    assert one == two
    run(a, vr, 0.005, 1)
    assert a.serializeFMUstate(a.getFMUstate()) != one
    a.freeInstance()


def deserialize_status(s, data):
    buf = ctypes.create_string_buffer(data, size=len(data))
    state = fmi2FMUstate()
    return s.dll.fmi2DeSerializeFMUstate(s.component, buf, ctypes.c_size_t(len(data)), ctypes.byref(state))


def test_damaged_truncated_and_foreign_bytes_are_refused_and_change_nothing(unpacked, tmp_path):
    a, vr = fmu_slaves.started(unpacked, reals={'p_sub': 800.0})
    run(a, vr, 0.0, 10)
    blob = bytearray(a.serializeFMUstate(a.getFMUstate()))
    rng = np.random.default_rng(2026)
    b, _ = fmu_slaves.started(unpacked, reals={'p_sub': 300.0})
    run(b, vr, 0.0, 3)
    before = b.getReal([vr[n] for n in OUTS])
    cases = [bytes(blob[:n]) for n in (0, 4, 8, 20, len(blob) // 2, len(blob) - 1)]
    for i in rng.integers(0, len(blob), 40):
        c = bytearray(blob)
        c[i] ^= 1 << int(rng.integers(0, 8))
        cases.append(bytes(c))
    cases.append(b'not an FMU state at all' * 10)
    for data in cases:
        assert deserialize_status(b, data) == 3  # fmi2Error
        # The instance is in the Error state now, where outputs may still be read:
        # the refused bytes changed nothing. Then a fresh instance for the next case.
        assert b.getReal([vr[n] for n in OUTS]) == before
        b.freeInstance()
        b, _ = fmu_slaves.started(unpacked, reals={'p_sub': 300.0})
        run(b, vr, 0.0, 3)
    b.freeInstance()
    # A state of another FMU of this library (the tract) is refused by GUID.
    tract = fmu_slaves.unpack('VocalTract', tmp_path / 'tract')
    t, _ = fmu_slaves.started(tract)
    with pytest.raises(FMICallException):
        t.deSerializeFMUstate(bytes(blob))
    a.freeInstance()


def test_a_small_buffer_and_a_foreign_state_pointer_are_errors(unpacked):
    a, _ = fmu_slaves.started(unpacked)
    saved = a.getFMUstate()
    size = ctypes.c_size_t()
    assert a.dll.fmi2SerializedFMUstateSize(a.component, saved, ctypes.byref(size)) == 0
    small = ctypes.create_string_buffer(size.value - 1)
    assert a.dll.fmi2SerializeFMUstate(a.component, saved, small, ctypes.c_size_t(size.value - 1)) == 3
    b, _ = fmu_slaves.started(unpacked)
    assert b.dll.fmi2SerializedFMUstateSize(b.component, saved, ctypes.byref(size)) == 3
    assert b.dll.fmi2SerializedFMUstateSize(b.component, saved, None) == 3
    a.freeInstance()
    b.freeInstance()


@pytest.mark.parametrize('name,inputs', [('VocalTract', {'wave_in': 120.0}), ('Lungs', {'p_lung': 800.0})])
def test_the_airways_serialize_and_continue_bit_identically(name, inputs, tmp_path):
    unpacked = fmu_slaves.unpack(name, tmp_path)
    a, vr = fmu_slaves.started(unpacked, reals=inputs)
    outs = [v for k, v in vr.items() if k in ('wave_out', 'p_rad', 'u_lips')]
    h = 1 / 44100
    for k in range(200):
        a.doStep(k * h, h)
    blob = a.serializeFMUstate(a.getFMUstate())
    ref = []
    for k in range(200, 300):
        a.doStep(k * h, h)
        ref.append(a.getReal(outs))
    assert max(abs(x) for r in ref for x in r) > 0, 'the tube should carry waves'
    b, _ = fmu_slaves.started(unpacked)
    b.setFMUstate(b.deSerializeFMUstate(blob))
    got = []
    for k in range(200, 300):
        b.doStep(k * h, h)
        got.append(b.getReal(outs))
    assert got == ref
    damaged = bytearray(blob)
    damaged[len(damaged) // 2] ^= 0x10
    assert deserialize_status(b, bytes(damaged)) == 3
    a.freeInstance()
    b.freeInstance()


def test_outputs_after_a_restore_belong_to_the_restored_inputs(unpacked):
    # A state saved right after an input change: its outputs are those of the new input.
    a, vr = fmu_slaves.started(unpacked, reals={'p_sub': 800.0})
    run(a, vr, 0.0, 10)
    a.setReal([vr['p_sub']], [300.0])
    q300 = a.getReal([vr['Q']])[0]
    saved = a.getFMUstate()
    run(a, vr, 0.01, 2)
    a.setFMUstate(saved)
    assert a.getReal([vr['p_sub']]) == [300.0]
    assert a.getReal([vr['Q']])[0] == q300
    a.freeInstance()


def test_a_model_exchange_state_round_trips_and_does_not_cross_interfaces(unpacked):
    from fmpy.fmi2 import FMU2Model
    d, md = unpacked
    def me():
        m = FMU2Model(guid=md.guid, unzipDirectory=d, modelIdentifier='VocalFold', instanceName='me')
        m.instantiate()
        m.setupExperiment(startTime=0.0)
        m.enterInitializationMode()
        m.setReal([md_vr(md, 'p_sub')], [800.0])
        m.exitInitializationMode()
        m.newDiscreteStates()
        m.enterContinuousTimeMode()
        return m
    import ctypes
    ptr = lambda x: x.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
    a = me()
    x = np.zeros(296)
    a.getContinuousStates(ptr(x), 296)
    x[:10] += 1e-5
    a.setContinuousStates(ptr(x), 296)
    a.setTime(0.002)
    a.getContinuousStates(ptr(x), 296)  # as stored (x → q → x rounds)
    blob = a.serializeFMUstate(a.getFMUstate())
    dx_a = np.zeros(296)
    a.getDerivatives(ptr(dx_a), 296)
    b = me()
    b.setFMUstate(b.deSerializeFMUstate(blob))
    xb, dx_b = np.zeros(296), np.zeros(296)
    b.getContinuousStates(ptr(xb), 296)
    b.getDerivatives(ptr(dx_b), 296)
    assert np.array_equal(xb, x) and np.array_equal(dx_b, dx_a)
    # ... and a Co-Simulation instance refuses it (and a CS state is refused by ME).
    c, _ = fmu_slaves.started(unpacked)
    with pytest.raises(FMICallException):
        c.deSerializeFMUstate(blob)
    cs_blob = fmu_slaves.started(unpacked)[0]
    cs_bytes = cs_blob.serializeFMUstate(cs_blob.getFMUstate())
    with pytest.raises(FMICallException):
        a.deSerializeFMUstate(cs_bytes)
    for inst in (a, b, c, cs_blob):
        inst.freeInstance()


def md_vr(md, name):
    return next(v.valueReference for v in md.modelVariables if v.name == name)


def test_co_simulation_reads_the_reduced_coordinates_or_nan(unpacked):
    full, vr = fmu_slaves.started(unpacked, reals={'p_sub': 800.0})
    full.doStep(0.0, 1e-3)
    assert np.isnan(full.getReal([vr['left.q[1]']])[0])  # no reduced basis: NaN, not an error
    full.doStep(1e-3, 1e-3)  # ... and the instance goes on
    reduced, _ = fmu_slaves.slave(unpacked)
    reduced.setupExperiment(startTime=0.0)
    reduced.enterInitializationMode()
    reduced.setInteger([vr['reduction']], [1])
    reduced.setReal([vr['p_sub']], [800.0])
    reduced.exitInitializationMode()
    reduced.doStep(0.0, 1e-3)
    q = reduced.getReal([vr['left.q[1]'], vr['der(left.qdot[1])']])
    assert all(np.isfinite(q)) and q[0] != 0.0
    full.freeInstance()
    reduced.freeInstance()
