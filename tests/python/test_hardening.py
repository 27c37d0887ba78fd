"""Inputs that used to hang or kill the host (issue 8), through the C ABI, FMPy and the
CLI: the fuzzer, the statuses a master sees (fmi2Discard with or without fmi2Terminated,
fmi2Error), the ranges importers read from modelDescription.xml, and the CLI's strict
parsing. The model-level checks are tests/hardening.rs.

Time limits here detect hangs (the failures ran for minutes or forever); they are not
speed measurements."""
import os
import subprocess
import time

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Discard, fmi2Error, fmi2LastSuccessfulTime, fmi2Terminated

import fuzz_abi
from fmu_slaves import slave, started, status_of, unpack

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
DEFAULT_PROFILE = os.path.join(ROOT, 'src', 'resources', 'default_profile.json')


def test_the_fuzzer_makes_20000_calls_without_a_crash_a_hang_or_a_word_on_stderr():
    seed = int(os.environ.get('VOCALFOLD_FUZZ_SEED', '1'))
    made, crashes, hangs, failures = fuzz_abi.campaign(20_000, seed, workers=2, verbose=False)
    assert made >= 20_000, (made, failures)
    assert (crashes, hangs, failures) == (0, 0, []), f'seed {seed}: {failures}'


# --- statuses a master sees -------------------------------------------------------

@pytest.fixture(scope='module')
def unpacked_fmus(tmp_path_factory):
    """Each of the three FMUs unpacked once for this module."""
    return {name: unpack(name, tmp_path_factory.mktemp(name)) for name in ['VocalFold', 'VocalTract', 'Lungs']}


@pytest.fixture(params=['VocalFold', 'VocalTract', 'Lungs'])
def unpacked(request, unpacked_fmus):
    return unpacked_fmus[request.param]


@pytest.fixture
def vocalfold(unpacked_fmus):
    return unpacked_fmus['VocalFold']


def test_a_blow_up_is_discard_with_terminated_and_keeps_the_last_good_state(vocalfold):
    # 30 kPa, over ten times phonation pressure, drives the linear folds past their range.
    s, vr = started(vocalfold, reals={'p_sub': 3e4})
    t, h = 0.0, 1e-4
    while True:
        q, t_good = s.getReal([vr['Q']])[0], t
        try:
            s.doStep(t, h)
        except FMICallException as e:
            assert e.status == fmi2Discard
            break
        t += h
        assert t < 0.05, 'no blow-up at 30 kPa'
    assert s.getBooleanStatus(fmi2Terminated)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(t_good, abs=1e-12)
    assert s.getReal([vr['Q']])[0] == q, 'the outputs are the last good ones'
    # The step cannot be retried from StepFailed (a master looping on it would hang).
    assert status_of(lambda: s.doStep(t, h)) == fmi2Error
    s.freeInstance()


def test_a_step_over_the_work_bound_is_discard_and_a_smaller_step_goes_on(vocalfold):
    s, vr = started(vocalfold)
    saved = s.getFMUstate()
    start = time.monotonic()
    assert status_of(lambda: s.doStep(0.0, 1e300)) == fmi2Discard
    assert time.monotonic() - start < 1.0
    assert not s.getBooleanStatus(fmi2Terminated)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == 0.0
    # The documented recovery: back to the saved state, then smaller steps.
    s.setFMUstate(saved)
    s.doStep(0.0, 1e-3)
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(1e-3)
    s.freeFMUstate(saved)
    s.freeInstance()


@pytest.mark.parametrize('name', ['VocalTract', 'Lungs'])
def test_an_airway_step_over_its_work_bound_is_discard(name, unpacked_fmus):
    s, vr = started(unpacked_fmus[name])
    saved = s.getFMUstate()
    # 11 s (485,100 samples at 44.1 kHz) is over the 10 s one call may advance.
    assert status_of(lambda: s.doStep(0.0, 485_100 / 44100)) == fmi2Discard
    assert not s.getBooleanStatus(fmi2Terminated)
    s.setFMUstate(saved)
    s.doStep(0.0, 1 / 44100)
    s.freeFMUstate(saved)
    s.freeInstance()


def test_a_step_too_small_to_integrate_is_an_error(vocalfold):
    # It used to fail as "K̂ not positive definite"; now a clear error, state kept.
    s, vr = started(vocalfold)
    saved = s.getFMUstate()
    q = s.getReal([vr['Q']])[0]
    assert status_of(lambda: s.doStep(0.0, 1e-300)) == fmi2Error
    assert s.getReal([vr['Q']])[0] == q
    # From Error, FMI 2.0 lets a master restore a state saved before it.
    s.setFMUstate(saved)
    s.doStep(0.0, 1e-4)
    s.freeFMUstate(saved)
    s.freeInstance()


# FMPy's simulate_fmu on a blow-up: test_phonation.py,
# test_a_numerical_blow_up_ends_the_run_with_its_time_and_place.


# --- ranges -----------------------------------------------------------------------

def bounded(md):
    return [v for v in md.modelVariables
            if v.causality in ('parameter', 'input') and v.type in ('Real', 'Integer')]


def test_fmpy_reads_a_range_for_every_number_a_user_sets(unpacked):
    # fmpy.dump (0.3.32) prints no min/max column; this is the model description it
    # reads them from, as its GUI and any importer do.
    d, md = unpacked
    missing = [v.name for v in bounded(md) if v.min is None or v.max is None]
    assert missing == []


def test_the_setters_refuse_exactly_outside_the_xml_range(unpacked):
    s, vr = slave(unpacked)
    d, md = unpacked
    wrong = []
    for v in bounded(md):
        lo, hi = float(v.min), float(v.max)
        if v.type == 'Real':
            inside, outside = [lo, hi], [np.nextafter(lo, -np.inf), np.nextafter(hi, np.inf)]
            setter = s.setReal
        else:
            inside, outside = [int(lo), int(hi)], [int(lo) - 1, int(hi) + 1]
            setter = s.setInteger
        # Integers with a further rule (n_slices is even) are probed at even values.
        if v.name == 'n_slices':
            inside = [x + (x % 2) for x in inside]
        for x in inside:
            try:
                setter([v.valueReference], [x])
            except FMICallException:
                wrong.append(f'{v.name} = {x} refused inside [{lo}, {hi}]')
                s.reset()
        for x in outside:
            try:
                setter([v.valueReference], [x])
                wrong.append(f'{v.name} = {x} accepted outside [{lo}, {hi}]')
            except FMICallException:
                s.reset()
    s.freeInstance()
    assert wrong == []


# --- the CLI ------------------------------------------------------------------------

def run_cli(cli_path, *args, tmp_path):
    """Runs the CLI in a child; returns (return code, stderr, seconds)."""
    start = time.monotonic()
    p = subprocess.Popen([cli_path, 'simulate', '--quiet', '--out', str(tmp_path / 'out.csv'), *args],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        _, err = p.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail(f'vocalfold simulate {" ".join(args)} hung')
    return p.returncode, err, time.monotonic() - start


@pytest.mark.parametrize('args, says', [
    (['--stop-time', 'inf'], '--stop-time inf'),
    (['--stop-time', '1e300'], 'rows, more than'),
    (['--stop-time', '-1'], '--stop-time -1'),
    (['--step', '1e-300'], 'below 1e-12 s'),
    (['--p-sub-ramp', '0'], '--p-sub-ramp 0:'),
    (['--p-sub-ramp', '-1'], '--p-sub-ramp -1:'),
    (['--p-sub-ramp', 'nan'], '--p-sub-ramp NaN:'),
    (['--stop-time', '1e-3', '--set', 'viscous_loss=True'], 'is not a Boolean'),
    (['--stop-time', '1e-3', '--set', 'viscous_loss=maybe'], 'is not a Boolean'),
])
def test_the_cli_refuses_what_it_used_to_misread_or_run_forever(cli_path, tmp_path, args, says):
    code, err, seconds = run_cli(cli_path, *args, tmp_path=tmp_path)
    assert code != 0 and says in err, err
    assert seconds < 5


def test_every_parameter_at_its_bounds_runs_or_says_why(cli_path, fmu_path, tmp_path):
    """Each number a user may set, alone at its declared min and at its max, in a 5 ms
    run of the default (adducted) folds and of open ones (rest_gap 0.1 mm): finite
    outputs, or a stated error; never a hang, a crash or a NaN. A state that is not
    finite is a NaN made by the model, not a blow-up (that is caught while finite):
    gamma_sep = 1, its min, gave Q = NaN on the open folds' flat strip."""
    from concurrent.futures import ThreadPoolExecutor
    import csv
    import fmpy
    md = fmpy.read_model_description(fmu_path)
    cases = [(v.name, bound, posture) for v in bounded(md) if v.causality == 'parameter'
             for bound in (v.min, v.max) for posture in ([], ['--set', 'rest_gap=1e-4'])
             if not (v.name == 'rest_gap' and posture)]

    def run(case):
        name, value, posture = case
        out = tmp_path / f'{name}_{value}_{len(posture)}.csv'
        p = subprocess.run([cli_path, 'simulate', '--quiet', '--stop-time', '0.005', '--out', str(out),
                            *posture, '--set', f'{name}={value}'], capture_output=True, text=True, timeout=300)
        what = f'{name} = {value} {" ".join(posture)}'
        if p.returncode != 0:
            said = (p.returncode == 1 and p.stderr.strip().startswith('vocalfold:')
                    and 'panicked' not in p.stderr and 'not finite' not in p.stderr)
            return None if said else f'{what}: rc {p.returncode} {p.stderr[-300:]}'
        rows = list(csv.reader(open(out)))[1:]
        finite = rows and all(np.isfinite(float(x)) for row in rows for x in row)
        return None if finite else f'{what}: non-finite output'

    with ThreadPoolExecutor(2) as pool:
        wrong = [w for w in pool.map(run, cases) if w]
    assert len(cases) > 200 and wrong == [], wrong


def test_the_cli_takes_strict_booleans(cli_path, tmp_path):
    for value in ['true', 'false', '1', '0']:
        code, err, _ = run_cli(cli_path, '--stop-time', '1e-4', '--set', f'viscous_loss={value}', tmp_path=tmp_path)
        assert code == 0, err


def profile_with_depth(tmp_path, depth):
    text = open(DEFAULT_PROFILE).read()
    assert '"depth": 0.9' in text
    path = tmp_path / f'depth-{depth}.json'
    path.write_text(text.replace('"depth": 0.9', f'"depth": {depth}'))
    return str(path)


def special_file(tmp_path, kind):
    if kind == 'fifo':
        path = tmp_path / 'profile.fifo'
        os.mkfifo(path)
        return str(path)
    return kind


@pytest.mark.parametrize('case', ['depth 1e6', 'depth 1000', 'depth 1e300', 'fifo', '/dev/zero'])
def test_a_bad_profile_is_refused_at_once_by_the_cli(cli_path, tmp_path, case):
    # depth 1e6 cm aborted the process asking for 6.3 GB, 1000 cm ran for minutes at
    # 1 GB, 1e300 panicked; a FIFO blocked forever, /dev/zero filled the memory.
    if case.startswith('depth'):
        path, says = profile_with_depth(tmp_path, case.split()[1]), 'depth'
    else:
        path, says = special_file(tmp_path, case), 'not a regular file'
    args = ['--stop-time', '1e-3', '--set', f'profile_file={path}']
    code, err, seconds = run_cli(cli_path, *args, tmp_path=tmp_path)
    assert code != 0 and says in err and path in err, err
    # Memory: tests/profile_memory.rs measures the process's high-water mark.
    assert seconds < 1.0
