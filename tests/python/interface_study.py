"""Issue 9: the reduced fold's cost held fixed as the mesh refines, by holding its
fold-air interface (`interface_size`: the medial nodes where flow, pressure loads and
contact act) at the default mesh's stations; and what that interface costs in accuracy.

At 800 Pa, 0.5 s runs measured over the last 0.3 s (source_study.simulate):
- the full-order fold at the default mesh, at a fine mesh (4.2x the DOFs), and at the
  fine mesh with the default mesh's interface (with its noise floor, p_sub × (1 + 1e-9));
- the reduced fold (`--modes`) at the fine mesh with the default interface,
  against the full-order fold with the same mesh and interface (issue 9's "same mesh and
  parameters").
Then the cost of a step: `vocalfold bench` pinned to one core (`taskset -c 1` where
there is one), the default mesh and the fine mesh alternating `--repeats` times, so
that the ratios come from runs side by side.

    python tests/python/interface_study.py [--modes 40 80 160 320] [--repeats 5]

Writes results/interface/ (table.csv, bench.csv, report.md).
"""
import argparse
import concurrent.futures as cf
import csv
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
from reduction_study import MEASURES, difference, meets  # noqa: E402
from source_study import EXE, ROOT, simulate  # noqa: E402

OUT = os.path.join(ROOT, 'results', 'interface')
DEFAULT_MESH = 3e-4  # modelDescription.xml's mesh_size start value [m]
FINE_MESH = 1.35e-4  # 4.2x the DOFs of a fold (issue 9: two meshes four times apart)
P_SUB = 800.0


def pinned_bench(settings, duration):
    """`vocalfold bench` of one case on one core: its JSON report."""
    path = os.path.join(OUT, 'bench_tmp.json')
    args = [EXE, 'bench', '--duration', str(duration), '--out', path]
    for k, v in settings.items():
        args += ['--set', f'{k}={v}']
    if shutil.which('taskset') and os.cpu_count() and os.cpu_count() > 1:
        args = ['taskset', '-c', '1'] + args
    subprocess.run(args, check=True, capture_output=True)
    with open(path) as f:
        return json.load(f)


def run_all(cases, tag):
    """The source measures of each case (label, settings, p_sub), two at a time."""
    with cf.ThreadPoolExecutor(2) as ex:
        futs = [ex.submit(simulate, s, p, tag=f'{tag}_{i}', out_dir=OUT) for i, (_, s, p) in enumerate(cases)]
        results = []
        for i, (case, f) in enumerate(zip(cases, futs)):
            results.append(f.result())
            print(f'[{i + 1}/{len(cases)}] {case[0]}:',
                  results[-1].get('error') or f"F0 {results[-1]['F0_Hz']:.2f} Hz", flush=True)
    return results


def compared(cases, results, ref, floor_run):
    """One row per case (label, settings, p_sub) with its measures, their differences
    from `ref` and the noise floor (`floor_run` against `ref`) beside them; a reduced
    case says whether it meets issue 9's tolerances."""
    floor = {k: difference(floor_run, ref, k) for k in MEASURES}
    rows = []
    for (label, s, p), m in zip(cases, results):
        row = {'case': label, 'p_sub_Pa': p, **s}
        if 'error' in m:
            row['error'] = m['error']
        else:
            for k in MEASURES + ('pulses_per_cycle', 'jitter', 'wall_s'):
                if k in m:
                    row[k] = m[k]
            for k in MEASURES:
                row['diff_' + k] = difference(m, ref, k)
                row['floor_' + k] = floor[k]
            if s.get('reduction'):
                row['meets_all'] = all(meets(row['diff_' + k], floor[k], k) for k in MEASURES)
        rows.append(row)
    return rows


def write_csv(rows, name):
    keys = sorted({k for r in rows for k in r}, key=lambda k: (k not in rows[0], k))
    with open(os.path.join(OUT, name), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)


def measure_table(rows):
    """The rows of `compared` as a Markdown table."""
    lines = ['| case | F0 [Hz] | mean [cm³/s] | AC [cm³/s] | CQ | MFDR [L/s²] | pulses | jitter | ΔF0 | Δmean | ΔAC | ΔCQ | ΔMFDR |',
             '|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        if 'error' in r:
            lines.append(f"| {r['case']} | {r['error']} |" + ' |' * 12)
            continue
        cells = [f"{r['F0_Hz']:.2f}", f"{r['mean_flow_cm3_s']:.1f}", f"{r['ac_flow_cm3_s']:.0f}",
                 f"{r['closed_quotient']:.3f}", f"{r['mfdr_L_s2']:.0f}",
                 f"{r.get('pulses_per_cycle', float('nan')):.2f}", f"{100 * r.get('jitter', float('nan')):.1f} %"]
        for k in MEASURES:
            d, fl = r['diff_' + k], r['floor_' + k]
            cells.append(f"{d:+.3f} [{fl:+.3f}]" if k == 'closed_quotient'
                         else f"{100 * d:+.2f} % [{100 * fl:+.2f} %]")
        lines.append(f"| {r['case']} | " + ' | '.join(cells) + ' |')
    return lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--modes', type=int, nargs='+', default=[40, 80, 160, 320])
    ap.add_argument('--repeats', type=int, default=5, help='alternating bench runs of each mesh')
    ap.add_argument('--bench-modes', type=int, nargs='+', default=[40, 160])
    ap.add_argument('--bench-duration', type=float, default=0.1, help='simulated seconds a bench run')
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    fine = {'mesh_size': FINE_MESH}
    fine_iface = dict(fine, interface_size=DEFAULT_MESH)
    cases = [
        ('full, default mesh', {}, P_SUB),
        ('full, fine mesh', fine, P_SUB),
        ('full, fine mesh, default interface', fine_iface, P_SUB),
        ('full, fine mesh, default interface, p_sub × (1 + 1e-9)', fine_iface, P_SUB * (1 + 1e-9)),
    ]
    for n in a.modes:
        cases.append((f'reduced {n}, fine mesh, default interface',
                      dict(fine_iface, reduction=1, n_modes=n), P_SUB))
    results = run_all(cases, 'iface')
    ref = results[2]
    rows = compared(cases, results, ref, results[3])
    write_csv(rows, 'table.csv')

    bench_cases = []
    for n in a.bench_modes:
        bench_cases += [
            (f'reduced {n}, default mesh', {'reduction': 1, 'n_modes': n}),
            (f'reduced {n}, fine mesh, default interface', dict(fine_iface, reduction=1, n_modes=n)),
            (f'reduced {n}, fine mesh, its own interface', dict(fine, reduction=1, n_modes=n)),
        ]
    runs = {label: [] for label, _ in bench_cases}
    coords = {}
    for r in range(a.repeats):
        for label, s in bench_cases:
            b = pinned_bench(s, a.bench_duration)
            runs[label].append(b['us_per_step'])
            coords[label] = (b['coordinates_per_fold'], b['dofs_per_fold'])
        print(f'bench round {r + 1}/{a.repeats}:',
              ', '.join(f'{v[-1]:.1f}' for v in runs.values()), 'µs', flush=True)
    with open(os.path.join(OUT, 'bench.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['case', 'dofs_per_fold', 'coordinates_per_fold', 'round', 'us_per_step'])
        for label, v in runs.items():
            for i, us in enumerate(v):
                w.writerow([label, coords[label][1], coords[label][0], i + 1, f'{us:.3f}'])
    report(rows, runs, coords, a.bench_modes)


def report(rows, runs, coords, bench_modes):
    lines = ['# The reduced fold with its interface held at the default mesh (issue 9)', '',
             f'{P_SUB:.0f} Pa, 0.5 s runs over the last 0.3 s. Differences against the full-order '
             f'fold at mesh_size {FINE_MESH} m with interface_size {DEFAULT_MESH} m (relative; CQ '
             'absolute); its noise floor (p_sub × (1 + 1e-9)) in brackets.', '']
    lines += measure_table(rows)
    lines += ['', '`vocalfold bench` pinned to one core, the cases alternating:', '',
              '| case | DOFs a fold | coordinates a fold | µs per step (fastest … slowest) | fastest / default mesh fastest |',
              '|---|---|---|---|---|']
    for label, v in runs.items():
        base = min(runs[label.split(',')[0] + ', default mesh'])
        lines.append(f"| {label} | {coords[label][1]} | {coords[label][0]} | {min(v):.1f} … {max(v):.1f} | "
                     f"{min(v) / base:.2f} |")
    for n in bench_modes:
        d, f = runs[f'reduced {n}, default mesh'], runs[f'reduced {n}, fine mesh, default interface']
        lines += ['', f'Round by round, {n} modes, fine mesh (default interface) / default mesh: '
                  + ', '.join(f'{y / x:.2f}' for x, y in zip(d, f))]
    with open(os.path.join(OUT, 'report.md'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


if __name__ == '__main__':
    main()
