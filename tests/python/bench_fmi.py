"""Issue 9: what a communication step costs through the FMI interface, beside the physics.

    .venv/bin/python tests/python/bench_fmi.py [--rounds 5] [--duration 0.2] [--cpu 1]

For the reduced 40-mode pair (`reduction = 1`) and the full-order pair, each round runs,
one after the other on one core (`taskset -c CPU`):
  - `vocalfold bench`: the model's own step (`Simulation::do_step`, outputs included), no FMI;
  - `tests/bench/fmi_loop.c` (built here with the system's C compiler): a C master that, at
    every 1/44,100 s communication step, sets p_sub, calls fmi2DoStep and reads every Real
    output of fmus/VocalFold.fmu through fmi2GetReal;
  - the same loop in Python through FMPy's FMU2Slave (a quarter of the steps).
so that the three are compared as ratios within one run (timings on this machine are
noisy: the fastest and the median of the rounds are reported). Needs fmus/VocalFold.fmu
(`vocalfold package`) and target/release/vocalfold. Writes results/bench_fmi.json.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(__file__))
import fmu_slaves  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
EXE = os.environ.get('VOCALFOLD_EXE', os.path.join(ROOT, 'target', 'release', 'vocalfold'))
FMU = os.path.join(ROOT, 'fmus', 'VocalFold.fmu')
HARNESS = os.path.join(ROOT, 'tests', 'bench', 'fmi_loop.c')
STEP = 1.0 / 44100.0
WARMUP = 0.02  # s simulated before the timing starts (into the limit cycle), as `vocalfold bench`
# Each model's start values and the share of `--duration` it is timed for (the full-order
# step costs about ten reduced ones).
CONFIGS = {'reduced, 40 modes': ({'reduction': '1'}, 1.0), 'full order': ({}, 0.25)}


def variables(md):
    """name -> (value reference, type letter r/i/b, causality) of an FMPy model description."""
    letters = {'Real': 'r', 'Integer': 'i', 'Boolean': 'b'}
    return {v.name: (v.valueReference, letters.get(v.type, '?'), v.causality) for v in md.modelVariables}


def unpack(work):
    """fmus/VocalFold.fmu extracted into `work` (`fmu_slaves.unpack`) and what the C master
    needs of it: (unpacked, GUID, shared library, resource URI)."""
    unpacked = fmu_slaves.unpack('VocalFold', work)
    d, md = unpacked
    binary = os.path.join(d, 'binaries', 'linux64', f'{md.coSimulation.modelIdentifier}.so')
    return unpacked, md.guid, binary, 'file://' + os.path.join(d, 'resources')


def pinned(cmd, cpu):
    return (['taskset', '-c', str(cpu)] + cmd) if cpu is not None and shutil.which('taskset') else cmd


def physics(settings, duration, cpu):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, 'bench.json')
        cmd = [EXE, 'bench', '--duration', repr(duration), '--out', out]
        for k, v in settings.items():
            cmd += ['--set', f'{k}={v}']
        subprocess.run(pinned(cmd, cpu), check=True, capture_output=True, text=True)
        with open(out) as f:
            return json.load(f)['us_per_step']


def real_outputs(var):
    """The value references of the Real outputs, Q's first (the checksum's)."""
    outputs = [vr for vr, t, c in var.values() if c == 'output' and t == 'r']
    return sorted(outputs, key=lambda vr: vr != var['Q'][0])


def build_harness(work):
    """tests/bench/fmi_loop.c compiled into `work` with the system's C compiler."""
    cc = shutil.which('cc') or shutil.which('gcc') or shutil.which('clang')
    if cc is None:
        raise RuntimeError('no C compiler (cc, gcc or clang) for tests/bench/fmi_loop.c')
    harness = os.path.join(work, 'fmi_loop')
    subprocess.run([cc, '-O2', '-o', harness, HARNESS, '-ldl'], check=True)
    return harness


def c_loop(harness, binary, guid, resources, var, settings, duration, cpu, warmup=WARMUP):
    """The C master's run: its JSON (us_per_step, checksum = Σ Q over every step)."""
    outputs = ','.join(str(vr) for vr in real_outputs(var))
    starts = [f'{var[k][1]}:{var[k][0]}={v}' for k, v in settings.items()]
    cmd = [harness, binary, guid, resources, repr(STEP), repr(warmup), repr(duration),
           str(var['p_sub'][0]), outputs] + starts
    r = subprocess.run(pinned(cmd, cpu), check=True, capture_output=True, text=True)
    return json.loads(r.stdout)


def fmpy_loop(unpacked, var, settings, duration, cpu, warmup=WARMUP):
    """The same loop in this process through FMPy (pinned to `cpu` while it runs):
    (µs a step, Σ Q over every step as the C master sums it)."""
    if cpu is not None and hasattr(os, 'sched_setaffinity'):
        before = os.sched_getaffinity(0)
        os.sched_setaffinity(0, {cpu})
    try:
        fmu, _ = fmu_slaves.slave(unpacked, instance_name='bench')
        fmu.setupExperiment(startTime=0.0)
        for k, v in settings.items():
            vr, t, _ = var[k]
            if t == 'i':
                fmu.setInteger([vr], [int(v)])
            elif t == 'b':
                fmu.setBoolean([vr], [v in ('1', 'true')])
            else:
                fmu.setReal([vr], [float(v)])
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        p_vr = [var['p_sub'][0]]
        p = fmu.getReal(p_vr)
        outputs = real_outputs(var)
        n_warm, n_timed = round(warmup / STEP), round(duration / STEP)
        t, t0, checksum = 0.0, None, 0.0
        for k in range(n_warm + n_timed):
            if k == n_warm:
                t0 = time.perf_counter()
            fmu.setReal(p_vr, p)
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=STEP)
            checksum += fmu.getReal(outputs)[0]
            t += STEP
        per_step = (time.perf_counter() - t0) / n_timed
        fmu.terminate()
        fmu.freeInstance()
        return per_step * 1e6, checksum
    finally:
        if cpu is not None and hasattr(os, 'sched_setaffinity'):
            os.sched_setaffinity(0, before)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--rounds', type=int, default=5)
    ap.add_argument('--duration', type=float, default=0.2, help='simulated time timed a run [s] (full order: a quarter)')
    ap.add_argument('--cpu', type=int, default=1 if (os.cpu_count() or 1) > 1 else 0)
    ap.add_argument('--out', default=os.path.join(ROOT, 'results', 'bench_fmi.json'))
    a = ap.parse_args()
    for path in (EXE, FMU):
        if not os.path.exists(path):
            sys.exit(f'{path} not found: run `cargo build --release` and `vocalfold package` first')
    with tempfile.TemporaryDirectory(prefix='vf-bench-fmi-') as work:
        try:
            harness = build_harness(work)
        except RuntimeError as e:
            sys.exit(str(e))
        unpacked, guid, binary, resources = unpack(work)
        var = variables(unpacked[1])
        samples = {c: {'physics': [], 'C master': [], 'FMPy master': []} for c in CONFIGS}
        for r in range(a.rounds):
            for name, (settings, share) in CONFIGS.items():
                d = a.duration * share
                s = samples[name]
                s['physics'].append(physics(settings, d, a.cpu))
                s['C master'].append(c_loop(harness, binary, guid, resources, var, settings, d, a.cpu)['us_per_step'])
                s['FMPy master'].append(fmpy_loop(unpacked, var, settings, d / 4, a.cpu)[0])
                print(f'round {r + 1}/{a.rounds} {name}: ' +
                      ', '.join(f'{k} {v[-1]:.2f} µs' for k, v in s.items()), flush=True)
    report = {'step_s': STEP, 'rounds': a.rounds, 'cpu': a.cpu,
              'real_outputs_read': len(real_outputs(var)),
              'configs': {}}
    print(f"\n| model | harness | µs a step (fastest / median of {a.rounds}) | × real time at 44.1 kHz (fastest) |")
    print('|---|---|---|---|')
    for name, s in samples.items():
        entry = {k: {'us_min': min(v), 'us_median': statistics.median(v), 'us_all': v,
                     'real_time_factor_best': (1e6 * STEP) / min(v)} for k, v in s.items()}
        entry['fmi_overhead_us_min'] = min(s['C master']) - min(s['physics'])
        entry['fmpy_overhead_us_min'] = min(s['FMPy master']) - min(s['physics'])
        report['configs'][name] = entry
        for k, e in entry.items():
            if isinstance(e, dict):
                print(f"| {name} | {k} | {e['us_min']:.2f} / {e['us_median']:.2f} | {e['real_time_factor_best']:.2f} |")
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    with open(a.out, 'w') as f:
        json.dump(report, f, indent=2)
    for name, e in report['configs'].items():
        print(f"{name}: the FMI C interface adds {e['fmi_overhead_us_min']:.2f} µs a step, "
              f"FMPy's Python loop {e['fmpy_overhead_us_min']:.2f} µs (fastest against fastest)")
    print(f'wrote {a.out}')


if __name__ == '__main__':
    main()
