"""The thesis's polyp studies, one command each, their cases run in parallel on
Dask:

    .venv/bin/python tests/python/study.py NAME [--scheduler tcp://host:8786]
        [--workers 2] [--serial] [--out results/study-NAME] [--mesh-size M]
        [--z-size Z] [--polyp-intervals N] [--exe PATH]

NAME is one of l16, mass-stiffness, mass-position, aspect, factorial (3D modal)
and pitch-intensity (2D co-simulations of the pair). The unit of work is one
`vocalfold modal` run of the 3D fold or one `vocalfold simulate` run of the
pair (the CLI, built by `cargo build --release`). Polyp cases that differ only
in the polyp's stiffness α_P share one mesh, so they are one task: one
`vocalfold modal --polyp-alphas` run that solves the first directly and the
others from its factor (`src/solver/nearby_modes.rs`), to the same backward
error. Each finished case is stored as `cases/<id>.json` the moment its task
returns, so an interrupted study resumes where it stopped (a task is rerun
whole if any of its cases is missing, so that its numbers never depend on the
interruption) and a worker that dies loses only the task it was running (Dask
reschedules it). Without --scheduler a LocalCluster of --workers processes
(one thread each) is started. Results: table.csv (every case, inputs and
outputs, with the shift against its healthy reference), metadata.json
(versions, mesh, timing) and the study's plots (study_analysis.py)."""

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import study_designs as designs
import analysis
from analysis import source_metrics
from settings_arg import name_value

ROOT = Path(__file__).resolve().parents[2]
EXE = ROOT / 'target' / 'release' / 'vocalfold'
# The modal study's default 3D mesh (vocalfold modal's defaults).
MESH_SIZE, Z_SIZE, POLYP_INTERVALS = 4.5e-4, 1.0e-3, 16
N_MODES = 4


def modal_command(case, mesh):
    cmd = [str(mesh['exe']), 'modal', '--dim', '3', '--modes', str(N_MODES), '--json-only',
           '--mesh-size', repr(mesh['mesh_size']), '--z-size', repr(mesh['z_size']),
           '--polyp-intervals', str(mesh['polyp_intervals']), '--set', 'left.polyp=true']
    for k, name in [('A', 'A'), ('B', 'B'), ('C', 'C'), ('c', 'c'), ('alpha', 'alpha')]:
        if k in case:
            cmd += ['--set', f'left.polyp.{name}={case[k]!r}']
    if case.get('healthy'):
        cmd.append('--healthy-reference')
    return cmd


def run_case(case, mesh):
    """One case through the CLI: a modal case or, kind 'simulate', a time run."""
    if case.get('kind') == 'simulate':
        return run_simulation(case, mesh)
    return run_modal(case, mesh)


def run_task(task, mesh):
    """One task: a list of cases; more than one only for polyp cases on one
    mesh that differ in α_P alone (`tasks`). Returns their rows."""
    if len(task) == 1:
        return [run_case(task[0], mesh)]
    return run_modal_sweep(task, mesh)


def _mesh_key(case):
    """What shapes a modal case's mesh and everything but the polyp's stiffness."""
    return tuple(sorted((k, repr(v)) for k, v in case.items() if k not in ('id', 'alpha')))


def _sweep_order(alphas):
    """The middle level first (solved directly), then the rest by distance from
    it, the higher of two equally far first: [2, 3, 4, 5] -> [3, 4, 2, 5]. Each
    later level starts from every level before it, so the middle one serves all."""
    levels = sorted(alphas)
    ref = levels[(len(levels) - 1) // 2]
    return sorted(levels, key=lambda a: (abs(a - ref), -a))


def tasks(cases):
    """The cases grouped into tasks, in the order of their first case."""
    groups = {}
    for c in cases:
        sweepable = c.get('kind') != 'simulate' and not c.get('healthy') and 'alpha' in c
        key = _mesh_key(c) if sweepable else ('single', c['id'])
        groups.setdefault(key, []).append(c)
    out = []
    for group in groups.values():
        by_alpha = {c['alpha']: c for c in group} if len(group) > 1 else None
        if by_alpha is None or len(by_alpha) != len(group):
            out.extend([c] for c in group)
        else:
            out.append([by_alpha[a] for a in _sweep_order(list(by_alpha))])
    return out


SIM_STOP, SIM_WINDOW = 0.3, 0.15  # s: run length, and the measured tail
# What `vocalfold simulate` says when the model leaves its range (a result, not an error).
LEFT_RANGE = 'the model left its range'


def _die_with_parent():
    """Linux: the case's process is killed with its worker (no orphans)."""
    try:
        import ctypes
        import signal
        ctypes.CDLL('libc.so.6').prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except OSError:
        pass


def run_cli(cmd):
    return subprocess.run(cmd, capture_output=True, text=True,
                          preexec_fn=_die_with_parent if sys.platform == 'linux' else None)


def run_simulation(case, mesh):
    """A 2D full-order co-simulation of the pair (`vocalfold simulate`, the FMU's
    code) at p_sub, measured over the last SIM_WINDOW s (analysis.source_metrics);
    a run the model refuses to continue (blow-up) is a row with status 'stopped'."""
    import numpy as np
    cmd = [str(mesh['exe']), 'simulate', '--quiet', '--stop-time', repr(SIM_STOP),
           '--p-sub', repr(case['p_sub'])]
    for name, value in case.get('set', {}).items():
        cmd += ['--set', f'{name}={value}']
    with tempfile.TemporaryDirectory(prefix='vf-study-') as out:
        csv_path = Path(out, 'run.csv')
        t0 = time.perf_counter()
        r = run_cli(cmd + ['--out', str(csv_path)])
        seconds = time.perf_counter() - t0
        row = {k: v for k, v in case.items() if k != 'set'}
        row.update(case.get('set', {}))
        row['seconds'] = seconds
        row['worker_pid'] = os.getpid()
        if r.returncode != 0:
            if LEFT_RANGE not in r.stderr:
                raise RuntimeError(f"case {case['id']}: vocalfold simulate failed: {r.stderr.strip()}")
            row['status'] = 'stopped'
            row['message'] = (r.stderr.strip().splitlines() or [''])[-1]
            return row
        d = np.genfromtxt(csv_path, delimiter=',', names=True, deletechars='')
    if d['time'][-1] < SIM_STOP - 1e-6:
        row['status'] = 'stopped'
        return row
    m = source_metrics(d, SIM_STOP - SIM_WINDOW)
    row.update(status='ok', **m)
    return row


def run_modal(case, mesh):
    """One modal case; returns its row (inputs, ω₁..ω₄, mass, DOFs, time).
    Runs on a Dask worker: it takes plain data and returns plain data."""
    with tempfile.TemporaryDirectory(prefix='vf-study-') as out:
        t0 = time.perf_counter()
        r = run_cli(modal_command(case, mesh) + ['--out-dir', out])
        seconds = time.perf_counter() - t0
        if r.returncode != 0:
            raise RuntimeError(f"case {case['id']}: vocalfold modal failed: {r.stderr.strip()}")
        d = json.loads(Path(out, 'modes.json').read_text())
    row = modal_row(case, d)
    row['seconds'] = seconds
    return row


def modal_row(case, d):
    """A case's row from its modes.json entry `d`."""
    row = {k: v for k, v in case.items()}
    for i, f in enumerate(d['frequencies_hz'][:N_MODES]):
        row[f'f{i + 1}_hz'] = f
    p = d['polyp']
    row['mass_kg'] = None if case.get('healthy') else p['mass_mesh_kg']
    row['mass_exact_kg'] = None if case.get('healthy') else p['mass_exact_kg']
    row['dofs'] = d['dofs']
    row['worker_pid'] = os.getpid()
    return row


def run_modal_sweep(task, mesh):
    """Polyp cases on one mesh at several α_P: one `vocalfold modal
    --polyp-alphas` run; each row's `seconds` is its share of the run's wall time."""
    alphas = [c['alpha'] for c in task]
    base = {k: v for k, v in task[0].items() if k != 'alpha'}
    with tempfile.TemporaryDirectory(prefix='vf-study-') as out:
        t0 = time.perf_counter()
        cmd = modal_command(base, mesh) + ['--polyp-alphas', ','.join(repr(a) for a in alphas),
                                           '--out-dir', out]
        r = run_cli(cmd)
        seconds = time.perf_counter() - t0
        if r.returncode != 0:
            ids = ', '.join(c['id'] for c in task)
            raise RuntimeError(f"cases {ids}: vocalfold modal failed: {r.stderr.strip()}")
        entries = json.loads(Path(out, 'alpha_sweep.json').read_text())['cases']
    rows = []
    for case, d in zip(task, entries):
        if d['polyp']['alpha'] != case['alpha']:
            raise RuntimeError(f"case {case['id']}: the sweep answered alpha {d['polyp']['alpha']}")
        row = modal_row(case, d)
        row['seconds'] = seconds / len(task)
        row['task_seconds'] = seconds
        rows.append(row)
    return rows


def identity(mesh):
    """What a stored case depends on beyond its inputs: the mesh settings and the
    executable's bytes (a rebuilt CLI makes stored cases stale)."""
    import hashlib
    h = hashlib.sha256(Path(mesh['exe']).read_bytes()).hexdigest()
    return {'mesh_size': mesh['mesh_size'], 'z_size': mesh['z_size'],
            'polyp_intervals': mesh['polyp_intervals'], 'exe_sha256': h}


def store(row, cases_dir):
    path = cases_dir / f"{row['id']}.json"
    tmp = path.with_suffix('.tmp')
    tmp.write_text(json.dumps(row, sort_keys=True))
    tmp.replace(path)  # atomic: a case file is whole or absent


def pending(cases, cases_dir, ident):
    """The cases not stored yet; refuses a folder holding cases of another identity."""
    todo = []
    for c in cases:
        path = cases_dir / f"{c['id']}.json"
        if not path.exists():
            todo.append(c)
            continue
        stored = json.loads(path.read_text()).get('identity')
        if stored != ident:
            raise SystemExit(f"{path} was computed with {stored}, not {ident} (another mesh, "
                             "other --set settings or another build of vocalfold): use another "
                             "--out or delete it")
    return todo


def pending_tasks(cases, todo):
    """The tasks of `cases` with a case in `todo`, each whole."""
    missing = {c['id'] for c in todo}
    return [t for t in tasks(cases) if any(c['id'] in missing for c in t)]


def run_serial(task_list, mesh, cases_dir, progress, ident):
    for t in task_list:
        for row in run_task(t, mesh):
            store({**row, 'identity': ident}, cases_dir)
        progress.update(len(t))


def run_dask(task_list, mesh, cases_dir, progress, ident, scheduler=None, workers=2):
    import cloudpickle
    from dask.distributed import Client, LocalCluster, as_completed
    # Ship run_task by value, so that a worker needs no copy of this module
    # (only the vocalfold executable at the same path).
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    cloudpickle.register_pickle_by_value(analysis)
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=':0')
        client = Client(cluster)
    try:
        # A task whose worker dies is rescheduled by Dask itself (its
        # allowed-failures); a task that fails in the model fails once and is
        # reported after the others are stored. Keys carry the identity, so
        # studies sharing a scheduler never share results across meshes or builds.
        tag = ident['exe_sha256'][:8] + f"-{mesh['mesh_size']:g}-{mesh['z_size']:g}-" \
            f"{mesh['polyp_intervals']}"
        futures = [client.submit(run_task, t, mesh, key=f"case-{t[0]['id']}-{tag}", pure=False)
                   for t in task_list]
        failures = []
        for fut in as_completed(futures):
            try:
                rows = fut.result()
            except Exception as e:  # noqa: BLE001 - reported below with the case
                failures.append(str(e))
                continue
            for row in rows:
                store({**row, 'identity': ident}, cases_dir)
            progress.update(len(rows))
        if failures:
            raise RuntimeError(f"{len(failures)} task(s) failed:\n" + '\n'.join(failures))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def table(cases, cases_dir):
    """Rows of every case, with the shifts against each case's healthy reference."""
    rows = {c['id']: json.loads((cases_dir / f"{c['id']}.json").read_text()) for c in cases}
    out = []
    for c in cases:
        row = dict(rows[c['id']])
        row.pop('identity', None)
        if c.get('kind') == 'simulate':
            row.pop('seconds', None)
            row.pop('worker_pid', None)
        elif not c.get('healthy'):
            ref = rows[designs.healthy_reference(c)['id']]
            for i in range(1, N_MODES + 1):
                row[f'f{i}_healthy_hz'] = ref[f'f{i}_hz']
                row[f'df{i}_hz'] = row[f'f{i}_hz'] - ref[f'f{i}_hz']
        out.append(row)
    return out


COLUMNS = ['id', 'healthy', 'A', 'B', 'C', 'c', 'alpha', 'pair', 'ratio', 'mass_kg',
           'mass_exact_kg'] + [f'f{i}_hz' for i in range(1, 5)] + \
          [f'f{i}_healthy_hz' for i in range(1, 5)] + [f'df{i}_hz' for i in range(1, 5)] + \
          ['dofs']


def write_csv(rows, path):
    """The table; per-run timing and worker stay in the case files and metadata,
    so that two runs of a study give identical tables."""
    import csv
    columns = COLUMNS
    if rows and rows[0].get('kind') == 'simulate':
        skip = {'seconds', 'worker_pid', 'identity'}
        columns = [k for k in rows[0] if k not in skip]
        columns += sorted({k for r in rows for k in r} - set(columns) - skip)
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction='ignore')
        w.writeheader()
        for r in rows:
            w.writerow({k: ('' if r.get(k) is None else
                            (repr(r[k]) if isinstance(r.get(k), float) else r.get(k, '')))
                        for k in columns})


def versions():
    import importlib.metadata as md
    v = {'python': platform.python_version(), 'machine': platform.processor() or platform.machine(),
         'cpus': os.cpu_count()}
    for pkg in ['dask', 'distributed', 'numpy', 'matplotlib']:
        try:
            v[pkg] = md.version(pkg)
        except md.PackageNotFoundError:
            v[pkg] = None
    try:
        v['vocalfold_commit'] = subprocess.run(['git', 'rev-parse', 'HEAD'], cwd=ROOT,
                                               capture_output=True, text=True).stdout.strip()
    except OSError:
        v['vocalfold_commit'] = None
    return v


def with_settings(cases, settings):
    """The simulation cases with `settings` (VocalFold parameters by name) added to
    each pair's own (a case's own value wins); refused for the modal studies, whose
    unit of work is the fold's modes, not a co-simulation."""
    if not settings:
        return cases
    if not all(c.get('kind') == 'simulate' for c in cases):
        raise SystemExit('--set applies to the co-simulation study (pitch-intensity), '
                         'not to the modal ones')
    return [{**c, 'set': {**settings, **c['set']}} for c in cases]


def run_study(name, out=None, serial=False, scheduler=None, workers=2, mesh_size=MESH_SIZE,
              z_size=Z_SIZE, polyp_intervals=POLYP_INTERVALS, exe=EXE, analyse=True,
              quiet=False, cases=None, settings=None):
    """Runs study `name` (or the given polyp `cases`, with their healthy
    references), with `settings` (NAME: value) in every co-simulation; returns the
    table's rows and the metadata."""
    from tqdm import tqdm
    if name not in designs.DESIGNS:
        raise SystemExit(f"unknown study {name!r}; one of {', '.join(designs.DESIGNS)}")
    if not Path(exe).exists():
        raise SystemExit(f"{exe} not found: run `cargo build --release` first")
    out = Path(out or ROOT / 'results' / f'study-{name}')
    cases_dir = out / 'cases'
    cases_dir.mkdir(parents=True, exist_ok=True)
    mesh = {'exe': str(exe), 'mesh_size': mesh_size, 'z_size': z_size,
            'polyp_intervals': polyp_intervals}
    meta_path = out / 'metadata.json'
    settings = dict(sorted((settings or {}).items()))
    ident = identity(mesh)
    if settings:
        # Cases of other settings are other cases: a folder holds one set.
        ident['settings'] = settings
    cases = with_settings(cases if cases is not None else designs.DESIGNS[name](), settings)
    if not any(c.get('kind') == 'simulate' for c in cases):
        cases = designs.with_references(cases)
    task_list = pending_tasks(cases, pending(cases, cases_dir, ident))
    run_now = sum(len(t) for t in task_list)
    t0 = time.perf_counter()
    with tqdm(total=len(cases), initial=len(cases) - run_now, desc=name, unit='case',
              disable=quiet) as progress:
        if serial:
            run_serial(task_list, mesh, cases_dir, progress, ident)
        else:
            run_dask(task_list, mesh, cases_dir, progress, ident, scheduler, workers)
    wall = time.perf_counter() - t0
    rows = table(cases, cases_dir)
    write_csv(rows, out / 'table.csv')
    case_seconds = [json.loads((cases_dir / f"{c['id']}.json").read_text())['seconds']
                    for c in cases]
    meta = {'study': name, 'cases': len(cases), 'run_now': run_now,
            'wall_seconds_this_run': wall, 'case_seconds_total': sum(case_seconds),
            'engine': 'serial' if serial else (scheduler or f'LocalCluster({workers})'),
            'mesh': mesh, 'settings': settings, 'identity': ident, 'modes': N_MODES,
            'versions': versions(),
            'date': time.strftime('%Y-%m-%dT%H:%M:%S%z')}
    meta_path.write_text(json.dumps(meta, indent=2))
    if analyse:
        import study_analysis
        study_analysis.analyse(name, rows, out)
    return rows, meta


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('name', choices=list(designs.DESIGNS))
    ap.add_argument('--out', type=Path)
    ap.add_argument('--serial', action='store_true', help='run in this process, no Dask')
    ap.add_argument('--scheduler', help='address of a running Dask scheduler')
    ap.add_argument('--workers', type=int, default=2, help='LocalCluster worker processes')
    ap.add_argument('--mesh-size', type=float, default=MESH_SIZE, help='section size [m]')
    ap.add_argument('--z-size', type=float, default=Z_SIZE, help='element length along z [m]')
    ap.add_argument('--polyp-intervals', type=int, default=POLYP_INTERVALS)
    ap.add_argument('--exe', type=Path, default=EXE,
                    help='the vocalfold executable (default: target/release/vocalfold)')
    ap.add_argument('--set', dest='settings', action='append', default=[], type=name_value,
                    metavar='NAME=VALUE',
                    help='a VocalFold parameter for every co-simulation of pitch-intensity, e.g. '
                         'large_deformation=true (repeatable; use another --out for each set)')
    a = ap.parse_args(argv)
    rows, meta = run_study(a.name, a.out, a.serial, a.scheduler, a.workers, a.mesh_size,
                           a.z_size, a.polyp_intervals, exe=a.exe.resolve(), settings=dict(a.settings))
    print(f"{meta['cases']} cases ({meta['run_now']} run now) in "
          f"{meta['wall_seconds_this_run']:.1f} s; wrote {a.out or 'results/study-' + a.name}/"
          "table.csv, metadata.json and plots")


if __name__ == '__main__':
    sys.path.insert(0, str(Path(__file__).parent))
    main()
