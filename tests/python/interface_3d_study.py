"""Issue 9: the 3D fold in time with its fold-air interface held coarser than the
section mesh (`interface_size`; README, Reduced folds). In every node plane the medial
nodes between two interface nodes are tied to them, so a reduced 3D fold carries half
the static vectors (one per interface DOF) and its step works on half the medial nodes.

At 800 Pa, 0.5 s runs measured over the last 0.3 s, the modal study's 3D mesh
(section 0.45 mm, z 1 mm): the full-order 3D fold with its own interface and with
interface_size 0.9 mm (its noise floor, p_sub × (1 + 1e-9), beside it); the reduced 3D
fold (`--modes`) with the 0.9 mm interface against the full one with it. Then
`vocalfold bench` pinned to one core, each reduced case with and without the coarser
interface, alternating (`--repeats`), with the wall time of each bench run (the
basis's build dominates it). About 25 minutes on two cores.

    python tests/python/interface_3d_study.py [--modes 160 400] [--repeats 2]

Writes results/interface/3d-table.csv, 3d-bench.csv, 3d-report.md.
"""
import argparse
import csv
import os
import sys
import time

sys.path.insert(0, os.path.dirname(__file__))
from interface_study import OUT, compared, measure_table, pinned_bench, run_all, write_csv  # noqa: E402

MESH = {'model_dim': 3, 'mesh_size': 4.5e-4, 'z_size': 1e-3}
INTERFACE = 9e-4  # twice the section size: 6 of the 12 medial nodes of a plane
P_SUB = 800.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--modes', type=int, nargs='+', default=[160, 400])
    ap.add_argument('--repeats', type=int, default=2)
    ap.add_argument('--bench-duration', type=float, default=0.005, help='simulated seconds a bench run')
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    coarse = dict(MESH, interface_size=INTERFACE)
    cases = [('full, own interface', MESH, P_SUB),
             ('full, 0.9 mm interface', coarse, P_SUB),
             ('full, 0.9 mm interface, p_sub × (1 + 1e-9)', coarse, P_SUB * (1 + 1e-9))]
    cases += [(f'reduced {n}, 0.9 mm interface', dict(coarse, reduction=1, n_modes=n), P_SUB)
              for n in a.modes]
    results = run_all(cases, 'iface3d')
    rows = compared(cases, results, results[1], results[2])
    write_csv(rows, '3d-table.csv')

    bench_cases = []
    for n in a.modes:
        bench_cases += [(f'reduced {n}, own interface', dict(MESH, reduction=1, n_modes=n)),
                        (f'reduced {n}, 0.9 mm interface', dict(coarse, reduction=1, n_modes=n))]
    runs = {label: [] for label, _ in bench_cases}
    for r in range(a.repeats):
        for label, s in bench_cases:
            t0 = time.time()
            b = pinned_bench(s, a.bench_duration)
            runs[label].append((b['us_per_step'], time.time() - t0, b['coordinates_per_fold']))
        print(f'bench round {r + 1}/{a.repeats}:',
              ', '.join(f'{v[-1][0]:.0f} µs' for v in runs.values()), flush=True)
    with open(os.path.join(OUT, '3d-bench.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['case', 'coordinates_per_fold', 'round', 'us_per_step', 'bench_wall_s'])
        for label, v in runs.items():
            for i, (us, wall, nc) in enumerate(v):
                w.writerow([label, nc, i + 1, f'{us:.1f}', f'{wall:.1f}'])

    lines = ['# The reduced 3D fold with a 0.9 mm interface (issue 9)', '',
             f'{P_SUB:.0f} Pa, 0.5 s runs over the last 0.3 s, 3D mesh 0.45 mm / 1 mm. Differences '
             'against the full-order 3D fold with the 0.9 mm interface; its noise floor in brackets.', '']
    lines += measure_table(rows)
    lines += ['', '`vocalfold bench` pinned to one core, alternating:', '',
              '| case | coordinates a fold | ms per step (each round) | bench wall time [s] (start-up and steps) |',
              '|---|---|---|---|']
    for label, v in runs.items():
        lines.append(f"| {label} | {v[0][2]} | " + ', '.join(f'{us / 1e3:.2f}' for us, _, _ in v)
                     + ' | ' + ', '.join(f'{w:.0f}' for _, w, _ in v) + ' |')
    with open(os.path.join(OUT, '3d-report.md'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


if __name__ == '__main__':
    main()
