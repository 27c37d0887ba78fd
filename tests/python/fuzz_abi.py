"""A seeded random call-sequence fuzzer over the C ABI of the three FMUs.

Each worker is a child process that loads the shared library and makes random calls —
valid and invalid call order, NULL arrays, wrong value references and types, NaN, ±inf,
denormals and huge values, absurd step sizes, FMU states that are foreign, freed or
another instance's — printing one line per call. The parent kills a child whose current
call runs over the time limit (a hang) and counts a child that dies by a signal (a
crash). Usage: python tests/python/fuzz_abi.py [--calls 200000] [--seed 1] [--workers 2]
"""
import argparse
import collections
import ctypes
import os
import random
import select
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
LIB = os.path.join(ROOT, 'target', 'release', 'libvocalfold.so')
CALL_LIMIT_S = 10.0


def child(seed, n_calls):
    from fmpy import read_model_description
    lib = ctypes.CDLL(LIB)
    c_vp, c_d, c_i, c_u, c_sz = ctypes.c_void_p, ctypes.c_double, ctypes.c_int, ctypes.c_uint, ctypes.c_size_t

    @ctypes.CFUNCTYPE(None, c_vp, ctypes.c_char_p, c_i, ctypes.c_char_p, ctypes.c_char_p)
    def logger(env, name, status, cat, msg):
        pass

    class Callbacks(ctypes.Structure):
        _fields_ = [('logger', c_vp), ('allocateMemory', c_vp), ('freeMemory', c_vp),
                    ('stepFinished', c_vp), ('componentEnvironment', c_vp)]
    callbacks = Callbacks(ctypes.cast(logger, c_vp), None, None, None, None)
    lib.fmi2Instantiate.restype = c_vp
    lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, c_i, ctypes.c_char_p, ctypes.c_char_p, c_vp, c_i, c_i]
    lib.fmi2SetupExperiment.argtypes = [c_vp, c_i, c_d, c_d, c_i, c_d]
    for name in ['fmi2EnterInitializationMode', 'fmi2ExitInitializationMode', 'fmi2Terminate', 'fmi2Reset']:
        getattr(lib, name).argtypes = [c_vp]
    lib.fmi2FreeInstance.argtypes = [c_vp]
    lib.fmi2FreeInstance.restype = None
    lib.fmi2DoStep.argtypes = [c_vp, c_d, c_d, c_i]
    lib.fmi2GetReal.argtypes = lib.fmi2SetReal.argtypes = [c_vp, c_vp, c_sz, c_vp]
    lib.fmi2GetInteger.argtypes = lib.fmi2SetInteger.argtypes = [c_vp, c_vp, c_sz, c_vp]
    lib.fmi2GetBoolean.argtypes = lib.fmi2SetBoolean.argtypes = [c_vp, c_vp, c_sz, c_vp]
    lib.fmi2GetString.argtypes = lib.fmi2SetString.argtypes = [c_vp, c_vp, c_sz, c_vp]
    lib.fmi2GetFMUstate.argtypes = [c_vp, c_vp]
    lib.fmi2SetFMUstate.argtypes = [c_vp, c_vp]
    lib.fmi2FreeFMUstate.argtypes = [c_vp, c_vp]
    lib.fmi2GetRealStatus.argtypes = lib.fmi2GetBooleanStatus.argtypes = [c_vp, c_i, c_vp]
    lib.fmi2SerializedFMUstateSize.argtypes = [c_vp, c_vp, c_vp]
    lib.fmi2SerializeFMUstate.argtypes = [c_vp, c_vp, c_vp, c_sz]
    lib.fmi2DeSerializeFMUstate.argtypes = [c_vp, c_vp, c_sz, c_vp]
    for name in ['fmi2EnterEventMode', 'fmi2EnterContinuousTimeMode']:
        getattr(lib, name).argtypes = [c_vp]
    lib.fmi2SetTime.argtypes = [c_vp, c_d]
    lib.fmi2NewDiscreteStates.argtypes = [c_vp, c_vp]
    lib.fmi2CompletedIntegratorStep.argtypes = [c_vp, c_i, c_vp, c_vp]
    for name in ['fmi2SetContinuousStates', 'fmi2GetDerivatives', 'fmi2GetContinuousStates',
                 'fmi2GetNominalsOfContinuousStates']:
        getattr(lib, name).argtypes = [c_vp, c_vp, c_sz]

    mds = {n: read_model_description(os.path.join(ROOT, 'modelDescription', f))
           for n, f in [('VocalFold', 'modelDescription.xml'), ('VocalTract', 'VocalTract.xml'), ('Lungs', 'Lungs.xml')]}
    rng = random.Random(seed)
    insts = []        # (handle, model name)
    phases = {}       # what the fuzzer believes: 0 instantiated, 1 set up, 2 initializing, 3 stepping
    states = []       # (instance handle, state handle)
    resource = ('file://' + os.path.join(ROOT, 'src', 'resources')).encode()
    reals = [0.0, 1.0, -1.0, 800.0, 1e-4, 1 / 44100, float('nan'), float('inf'), -float('inf'), 5e-324, 1e300,
             -1e300, 1e-300, 2.2e-308, 0.03, 44100.0, 0.5]
    steps = [1 / 44100, 2 / 44100, 1e-4, 1e-3, 0.0, -1e-3, 1e-300, 1e300, 1e6, float('nan'), 0.5e-5, 0.01]
    strings = [b'', b'a', b'i', b'x', b'/dev/zero', b'/nonexistent.csv', b'\xff\xfe', b'a' * 5000]

    def vr_of(model):
        vars_ = mds[model].modelVariables
        v = rng.choice(vars_)
        return v.valueReference if rng.random() < 0.9 else rng.randrange(0, 300), v.type

    for k in range(n_calls):
        op = rng.random()
        name = ''
        if op < 0.03 or not insts:
            model = rng.choice(list(mds))
            guid = mds[model].guid.encode() if rng.random() < 0.9 else b'{bad}'
            name = 'Instantiate'
            h = lib.fmi2Instantiate(b'fuzz' if rng.random() < 0.95 else None, 1 if rng.random() < 0.8 else 0,
                                    guid, resource if rng.random() < 0.8 else None,
                                    ctypes.byref(callbacks) if rng.random() < 0.95 else None, 0, rng.random() < 0.5)
            if h:
                insts.append((h, model))
                if len(insts) > 6:
                    old, _ = insts.pop(0)
                    states[:] = [s for s in states if s[0] != old]
                    lib.fmi2FreeInstance(old)
        else:
            h, model = rng.choice(insts)
            target = h if rng.random() < 0.97 else None
            r = rng.random()
            phase = phases.get(h, 0)
            if rng.random() < 0.5 and phase < 3:
                # State-aware half: the legal next call, so that many instances get to step.
                r = [0.0, 0.07, 0.13, 0.2][phase] + 1e-9
            valid_step = phase == 3 and rng.random() < 0.5
            if r < 0.06:
                name = 'SetupExperiment'
                if lib.fmi2SetupExperiment(target, 0, 0.0, rng.choice([0.0, 0.0, 0.0, 1.0, float('nan')]),
                                           rng.random() < 0.3, rng.choice([0.1, 1.0, -1.0, float('inf')])) == 0:
                    phases[h] = 1
            elif r < 0.12:
                name = 'EnterInitializationMode'
                if lib.fmi2EnterInitializationMode(target) == 0:
                    phases[h] = 2
            elif r < 0.18:
                name = 'ExitInitializationMode'
                if lib.fmi2ExitInitializationMode(target) == 0:
                    phases[h] = 3
            elif r < 0.40 or valid_step:
                name = 'DoStep'
                t_now = c_d()
                lib.fmi2GetRealStatus(h, 2, ctypes.byref(t_now))  # fmi2LastSuccessfulTime (mostly the right t)
                t_call = t_now.value if rng.random() < 0.8 or valid_step else rng.choice([0.0, 1e-4, -1.0])
                step = rng.choice(steps[:3]) if valid_step else rng.choice(steps)
                status = lib.fmi2DoStep(target, t_call, step, 1)
                if status == 3:
                    phases[h] = 4  # Error: only Reset helps
                    if rng.random() < 0.5 and lib.fmi2Reset(h) == 0:
                        phases[h] = 0
                name += f'={status}'
            elif r < 0.55:
                vr, ty = vr_of(model)
                n = rng.choice([1, 1, 1, 0, 2])
                vrs = (c_u * max(n, 1))(*([vr] * max(n, 1)))
                arr_vr = vrs if rng.random() < 0.95 else None
                if ty == 'Real':
                    name = 'SetReal'
                    vals = (c_d * max(n, 1))(*([rng.choice(reals)] * max(n, 1)))
                    lib.fmi2SetReal(target, arr_vr, n, vals if rng.random() < 0.95 else None)
                elif ty == 'Integer':
                    name = 'SetInteger'
                    vals = (c_i * max(n, 1))(*([rng.choice([0, 1, 2, -1, 16, 7, 2 ** 31 - 1])] * max(n, 1)))
                    lib.fmi2SetInteger(target, arr_vr, n, vals if rng.random() < 0.95 else None)
                elif ty == 'Boolean':
                    name = 'SetBoolean'
                    vals = (c_i * max(n, 1))(*([rng.choice([0, 1, 7])] * max(n, 1)))
                    lib.fmi2SetBoolean(target, arr_vr, n, vals if rng.random() < 0.95 else None)
                else:
                    name = 'SetString'
                    vals = (ctypes.c_char_p * max(n, 1))(*([rng.choice(strings + [None])] * max(n, 1)))
                    lib.fmi2SetString(target, arr_vr, n, vals if rng.random() < 0.95 else None)
            elif r < 0.72:
                vr, ty = vr_of(model)
                name = 'Get' + ty
                n = rng.choice([1, 1, 0, 3])
                vrs = (c_u * max(n, 1))(*([vr] * max(n, 1)))
                buf = (c_d * max(n, 1))() if ty == 'Real' else (c_i * max(n, 1))() if ty != 'String' else (c_vp * max(n, 1))()
                fn = {'Real': lib.fmi2GetReal, 'Integer': lib.fmi2GetInteger, 'Boolean': lib.fmi2GetBoolean,
                      'String': lib.fmi2GetString}[ty]
                fn(target, vrs if rng.random() < 0.95 else None, n, buf if rng.random() < 0.95 else None)
            elif r < 0.80:
                name = 'GetFMUstate'
                st = c_vp()
                if lib.fmi2GetFMUstate(target, ctypes.byref(st) if rng.random() < 0.95 else None) == 0 and st.value:
                    states.append((h, st.value))
            elif r < 0.83 and states:
                # Serialize a state (sometimes with a short buffer), damage the bytes at
                # random, and read them back: a clear error or a state, never a crash.
                name = 'SerializeFMUstate'
                _, st = rng.choice(states)
                size = c_sz()
                if lib.fmi2SerializedFMUstateSize(target, st, ctypes.byref(size) if rng.random() < 0.95 else None) == 0:
                    n_bytes = size.value - (1 if rng.random() < 0.1 else 0)
                    buf = ctypes.create_string_buffer(max(n_bytes, 1))
                    if lib.fmi2SerializeFMUstate(target, st, buf, n_bytes) == 0:
                        data = bytearray(buf.raw[:n_bytes])
                        for _ in range(rng.choice([0, 0, 1, 3])):
                            data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
                        if rng.random() < 0.2:
                            data = data[:rng.randrange(len(data) + 1)]
                        name = 'DeSerializeFMUstate'
                        back = c_vp()
                        raw = ctypes.create_string_buffer(bytes(data), max(len(data), 1))
                        if lib.fmi2DeSerializeFMUstate(target, raw, len(data), ctypes.byref(back)) == 0 and back.value:
                            states.append((h, back.value))
            elif r < 0.86 and states:
                name = 'SetFMUstate'
                _, st = rng.choice(states)
                lib.fmi2SetFMUstate(target, st if rng.random() < 0.95 else None)
            elif r < 0.90 and states:
                name = 'FreeFMUstate'
                i = rng.randrange(len(states))
                owner, st = states[i]
                box = c_vp(st)
                lib.fmi2FreeFMUstate(owner if rng.random() < 0.9 else target, ctypes.byref(box))
                if rng.random() < 0.9:
                    states.pop(i)  # sometimes keep it: a freed state is reused later
            elif r < 0.915:
                # Model Exchange calls (legal on instances made with fmuType 0, errors elsewhere);
                # nx never exceeds the buffer: a caller that lies about its buffer is not the FMU's bug.
                nx_all = 296
                buf = (c_d * nx_all)(*[rng.choice(reals) for _ in range(nx_all)])
                nx = rng.choice([nx_all, nx_all, 0, 5, nx_all - 1])
                arr = buf if rng.random() < 0.95 else None
                me = rng.randrange(9)
                name = ['SetTime', 'EnterEventMode', 'NewDiscreteStates', 'EnterContinuousTimeMode',
                        'CompletedIntegratorStep', 'SetContinuousStates', 'GetDerivatives',
                        'GetContinuousStates', 'GetNominalsOfContinuousStates'][me]
                if me == 0:
                    lib.fmi2SetTime(target, c_d(rng.choice(reals)))
                elif me == 1:
                    lib.fmi2EnterEventMode(target)
                elif me == 2:
                    info = (ctypes.c_int * 8)()
                    lib.fmi2NewDiscreteStates(target, info if rng.random() < 0.9 else None)
                elif me == 3:
                    lib.fmi2EnterContinuousTimeMode(target)
                elif me == 4:
                    a, b = c_i(), c_i()
                    lib.fmi2CompletedIntegratorStep(target, 1, ctypes.byref(a) if rng.random() < 0.9 else None,
                                                    ctypes.byref(b) if rng.random() < 0.9 else None)
                elif me == 5:
                    lib.fmi2SetContinuousStates(target, arr, nx)
                else:
                    fn = [lib.fmi2GetDerivatives, lib.fmi2GetContinuousStates,
                          lib.fmi2GetNominalsOfContinuousStates][me - 6]
                    fn(target, arr, nx)
            elif r < 0.93:
                name = 'Status'
                v = c_d()
                lib.fmi2GetRealStatus(target, rng.choice([0, 1, 2, 3, 4]), ctypes.byref(v) if rng.random() < 0.9 else None)
                b = c_i()
                lib.fmi2GetBooleanStatus(target, rng.choice([3, 4, 2]), ctypes.byref(b) if rng.random() < 0.9 else None)
            elif r < 0.96:
                name = 'Reset'
                if lib.fmi2Reset(target) == 0:
                    phases[h] = 0
            elif r < 0.98:
                name = 'Terminate'
                lib.fmi2Terminate(target)
            else:
                name = 'FreeInstance'
                insts.remove((h, model))
                states[:] = [s for s in states if s[0] != h]
                lib.fmi2FreeInstance(h)
        sys.stdout.write(f'{k} {name}\n')
        sys.stdout.flush()
    for h, _ in insts:
        lib.fmi2FreeInstance(h)
    sys.stdout.write('done\n')
    sys.stdout.flush()


def campaign(calls, seed, workers=2, per_child=2000, verbose=True, tally=None):
    """Runs `calls` calls in children of `per_child` calls each, `workers` at a time.
    Returns (calls made, crashes, hangs, failures) with a description of each failure;
    `tally`, if given, counts the calls by name (DoStep by status)."""
    jobs = [(seed * 100003 + i, min(per_child, calls - i * per_child)) for i in range((calls + per_child - 1) // per_child)]
    made, crashes, hangs, failures = 0, 0, 0, []
    running = []
    t0 = last_print = time.time()

    def start(job):
        # stderr to a file (a pipe could fill and block the child): the FMUs speak
        # only through the logger, so anything on it is a failure too.
        err = tempfile.TemporaryFile(mode='w+')
        p = subprocess.Popen([sys.executable, __file__, '--child', str(job[0]), str(job[1])],
                             stdout=subprocess.PIPE, stderr=err, text=True, bufsize=1)
        return {'p': p, 'job': job, 'last': time.time(), 'line': '', 'count': 0, 'err': err}

    def stderr_of(w):
        w['err'].seek(0)
        text = w['err'].read()
        w['err'].close()
        return text

    while jobs or running:
        while jobs and len(running) < workers:
            running.append(start(jobs.pop(0)))
        for w in list(running):
            p = w['p']
            ready, _, _ = select.select([p.stdout], [], [], 0.05)
            if ready:
                line = p.stdout.readline()
                if line:
                    w['last'] = time.time()
                    if line.strip() == 'done':
                        pass
                    else:
                        w['line'] = line.strip()
                        w['count'] += 1
                        if tally is not None:
                            tally[w['line'].split(' ', 1)[-1]] += 1
                    continue
            if p.poll() is not None:
                rest = [l for l in p.stdout.read().splitlines() if l and l != 'done']
                w['count'] += len(rest)
                if tally is not None:
                    tally.update(l.split(' ', 1)[-1] for l in rest)
                made += w['count']
                printed = stderr_of(w)
                if p.returncode < 0:
                    crashes += 1
                    failures.append(f'crash (signal {-p.returncode}) in seed {w["job"][0]} after {w["line"]}')
                elif p.returncode != 0:
                    failures.append(f'child error {p.returncode} in seed {w["job"][0]}: {printed[-300:]}')
                elif printed:
                    failures.append(f'stderr output in seed {w["job"][0]}: {printed[-300:]}')
                running.remove(w)
            elif time.time() - w['last'] > CALL_LIMIT_S:
                p.kill()
                p.wait()
                stderr_of(w)
                made += w['count']
                hangs += 1
                failures.append(f'hang over {CALL_LIMIT_S} s in seed {w["job"][0]} after {w["line"]}')
                running.remove(w)
        if verbose and time.time() - last_print > 1.0:
            last_print = time.time()
            print(f'\r  {made} calls, {crashes} crashes, {hangs} hangs, {time.time() - t0:.0f} s', end='', flush=True)
    if verbose:
        print()
    return made, crashes, hangs, failures


def main():
    if len(sys.argv) > 1 and sys.argv[1] == '--child':
        child(int(sys.argv[2]), int(sys.argv[3]))
        return
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--calls', type=int, default=200_000)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--workers', type=int, default=2)
    a = ap.parse_args()
    tally = collections.Counter()
    made, crashes, hangs, failures = campaign(a.calls, a.seed, a.workers, tally=tally)
    for f in failures:
        print(f)
    steps = {k: v for k, v in sorted(tally.items()) if k.startswith('DoStep')}
    print('DoStep by status (0 OK, 2 Discard, 3 Error):', steps)
    print('calls by name:', dict(sorted((k, v) for k, v in tally.items() if not k.startswith('DoStep'))))
    print(f'{made} calls: {crashes} crashes, {hangs} hangs')
    sys.exit(1 if failures else 0)


if __name__ == '__main__':
    main()
