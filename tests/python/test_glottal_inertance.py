"""The glottal air's inertia (glottal_inertance = true) through the FMU: the slices'
flows are part of the FMU state (a serialized state continues bit for bit), the air
starts from rest, the inertance skews the flow pulse toward closure (Rothenberg
1981: the flow's peak lags the area's), and what cannot carry the flow states
(Model Exchange) refuses the setting with a message."""
import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Model

import fmu_slaves
from analysis import source_metrics

# The serialization tests' unpacked FMU (a fixture) and their save-and-restore run.
from test_serialized_state import continued_in_a_fresh_instance, unpacked  # noqa: E402,F401


def test_the_air_s_flows_are_in_the_fmu_state(unpacked):
    a, vr = fmu_slaves.started(unpacked, reals={'p_sub': 800.0}, booleans={'glottal_inertance': True})
    # The air starts at rest: no flow at t = 0, though the pressure is on.
    assert a.getReal([vr['Q']])[0] == 0.0
    check = lambda b: b.getBoolean([vr['glottal_inertance']]) == [True] or pytest.fail(
        'glottal_inertance was not restored')
    reference, again = continued_in_a_fresh_instance(unpacked, a, vr, check)
    assert max(abs(r[0]) for r in reference) > 1e-5, 'the air should be moving'
    assert again == reference


def flow_lag(d, t0, period):
    """The delay of the flow behind the glottal area [s]: the lag, within half a
    period, at which their fluctuations correlate best."""
    keep = d['time'] >= t0
    q, a = d['Q'][keep], d['A_min'][keep]
    q, a = q - q.mean(), a - a.mean()
    dt = d['time'][1] - d['time'][0]
    half = int(0.5 * period / dt)
    lags = range(-half, half + 1)
    score = [np.dot(a[max(0, -k):len(a) - max(0, k)], q[max(0, k):len(q) - max(0, -k)]) for k in lags]
    return lags[int(np.argmax(score))] * dt


def test_the_inertance_delays_the_flow_behind_the_area(fmu_path):
    lag = {}
    for inertance in (False, True):
        d = fmpy.simulate_fmu(fmu_path, stop_time=0.2, output_interval=1.0 / 44100,
                              start_values={'p_sub': 800.0, 'glottal_inertance': inertance})
        m = source_metrics(d, 0.1)
        assert m['cycles'] >= 10, 'both should phonate'
        lag[inertance] = flow_lag(d, 0.1, 1.0 / m['F0_Hz'])
    # At least one output interval more: the skew is the inertance's, not the sampling's.
    assert lag[True] >= lag[False] + 1.0 / 44100, f'flow lags the area by {lag[True]:.3e} s with, {lag[False]:.3e} s without'


def test_model_exchange_refuses_the_air_s_flow_states(fmu_path, tmp_path):
    d, md = fmu_slaves.unpack('VocalFold', tmp_path)
    m = FMU2Model(guid=md.guid, unzipDirectory=d, modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName='me')
    vr = {v.name: v.valueReference for v in md.modelVariables}
    m.instantiate()
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.setBoolean([vr['glottal_inertance']], [True])
    with pytest.raises(fmpy.fmi1.FMICallException):
        m.exitInitializationMode()
    m.freeInstance()
