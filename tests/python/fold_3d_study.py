"""Issue 9: the 3D fold in time (model_dim = 3). At 800 Pa, each case run 0.5 s and
measured over its last 0.3 s (tests/python/analysis.py):
  - basis: the reduced 3D fold (reduction = 1, n_modes 20-160) against the full-order
    3D fold at the same mesh, beside the full model's noise floor (p_sub × (1 + 1e-9));
  - mesh: the section size and the element length along z refined, full order and
    reduced (40 modes), against the finest of each;
  - 2D: the 2D section (the FMU's default model) at the same section sizes;
  - cost: µs per step of each case (`vocalfold bench`, all in this one script).
Writes results/fold3d/ (table.csv, bench.csv, report.md). About 70 min on 2 cores (the
full-order 3D runs take 6-28 min each).

    python tests/python/fold_3d_study.py [--quick]   # --quick: the basis series only
"""
import argparse
import concurrent.futures as cf
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from reduction_study import bench  # noqa: E402
from source_study import ROOT, simulate  # noqa: E402

OUT = os.path.join(ROOT, 'results', 'fold3d')
MEASURES = ('F0_Hz', 'mean_flow_cm3_s', 'ac_flow_cm3_s', 'closed_quotient', 'mfdr_L_s2')
TOLERANCE = {'F0_Hz': 0.01, 'mean_flow_cm3_s': 0.02, 'ac_flow_cm3_s': 0.03,
             'closed_quotient': 0.03, 'mfdr_L_s2': 0.05}
THREE_D = {'model_dim': 3}
BASE_MESH = {'mesh_size': 4.5e-4, 'z_size': 1e-3}
P_SUB = 800.0


def cases(quick):
    c = [('full', 'basis', dict(THREE_D, **BASE_MESH), P_SUB),
         ('full, p_sub × (1 + 1e-9)', 'basis', dict(THREE_D, **BASE_MESH), P_SUB * (1 + 1e-9))]
    for n in (20, 40, 80, 160):
        c.append((f'reduced {n}', 'basis', dict(THREE_D, **BASE_MESH, reduction=1, n_modes=n), P_SUB))
    c.append(('reduced 40, p_sub × (1 + 1e-9)', 'basis',
              dict(THREE_D, **BASE_MESH, reduction=1, n_modes=40), P_SUB * (1 + 1e-9)))
    if quick:
        return c
    for h, dz in ((6e-4, 1.5e-3), (4.5e-4, 5e-4), (3e-4, 1e-3), (3e-4, 7.5e-4)):
        mesh = {'mesh_size': h, 'z_size': dz}
        c.append((f'full {h * 1e3:.2f}/{dz * 1e3:.2f} mm', 'mesh', dict(THREE_D, **mesh), P_SUB))
        c.append((f'reduced 40 {h * 1e3:.2f}/{dz * 1e3:.2f} mm', 'mesh',
                  dict(THREE_D, **mesh, reduction=1, n_modes=40), P_SUB))
    for h in (4.5e-4, 3e-4):
        c.append((f'2D {h * 1e3:.2f} mm', '2D', {'mesh_size': h}, P_SUB))
    return c


def relative(m, ref, key):
    if key == 'closed_quotient':
        return m[key] - ref[key]
    return (m[key] - ref[key]) / ref[key] if ref[key] else float('nan')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--quick', action='store_true', help='the basis series only')
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    todo = cases(a.quick)
    with cf.ThreadPoolExecutor(2) as ex:
        futs = [ex.submit(simulate, s, p, 0.5, 0.3, f'fold3d_{i}', OUT) for i, (_, _, s, p) in enumerate(todo)]
        results = []
        for i, (case, f) in enumerate(zip(todo, futs)):
            results.append(f.result())
            m = results[-1]
            print(f'[{i + 1}/{len(todo)}] {case[0]}:', m.get('error') or
                  f"F0 {m['F0_Hz']:.2f} Hz, mean {m['mean_flow_cm3_s']:.1f} cm3/s, {m['wall_s']:.0f} s", flush=True)
    rows = []
    for (label, group, settings, p), m in zip(todo, results):
        row = {'case': label, 'group': group, 'p_sub_Pa': p, **settings}
        row.update({k: m.get(k) for k in (*MEASURES, 'jitter', 'pulses_per_cycle', 'wall_s', 'error')})
        rows.append(row)
    ref = results[0]
    for row, m in zip(rows, results):
        if row['group'] == 'basis' and 'error' not in m and 'error' not in ref:
            for k in MEASURES:
                row['diff_' + k] = relative(m, ref, k)
    costs = []
    seen = set()
    for label, _, settings, p in todo:
        key = json.dumps(settings, sort_keys=True)
        if key in seen:
            continue
        seen.add(key)
        b = bench(settings, 0.02, OUT)
        costs.append((label, b))
        print(f'bench {label}: {b["us_per_step"]:.0f} µs a step', flush=True)
    keys = sorted({k for r in rows for k in r}, key=lambda k: (k not in rows[0], k))
    with open(os.path.join(OUT, 'table.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    base = costs[0][1]['us_per_step']
    with open(os.path.join(OUT, 'bench.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['case', 'dofs_per_fold', 'coordinates_per_fold', 'us_per_step', 'ratio_to_full_3d',
                    'real_time_factor_44k1'])
        for label, b in costs:
            w.writerow([label, b['dofs_per_fold'], b['coordinates_per_fold'], f"{b['us_per_step']:.1f}",
                        f"{b['us_per_step'] / base:.3f}", f"{b['real_time_factor_44k1']:.4f}"])
    report(rows, costs)


def fmt(r, k):
    v = r.get(k)
    if v is None:
        return ''
    return f'{v:.3f}' if k == 'closed_quotient' else f'{v:.1f}'


def report(rows, costs):
    lines = ['# The 3D fold in time (issue 9)', '',
             f'800 Pa, 0.5 s runs measured over the last 0.3 s; base 3D mesh: section '
             f'{BASE_MESH["mesh_size"] * 1e3:.2f} mm, z {BASE_MESH["z_size"] * 1e3:.1f} mm. '
             'Basis rows: differences from the full-order 3D fold (relative; CQ absolute), '
             'the p_sub × (1 + 1e-9) rows are the noise floor.', '',
             '| case | F0 [Hz] | mean [cm³/s] | AC [cm³/s] | CQ | MFDR [L/s²] | jitter | pulses/cycle | '
             'ΔF0 | Δmean | ΔAC | ΔCQ | ΔMFDR |',
             '|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        if r.get('error'):
            lines.append(f"| {r['case']} | {r['error']} |" + ' |' * 11)
            continue
        diffs = []
        for k in MEASURES:
            d = r.get('diff_' + k)
            diffs.append('' if d is None else (f'{d:+.3f}' if k == 'closed_quotient' else f'{100 * d:+.2f} %'))
        lines.append(f"| {r['case']} | " + ' | '.join(fmt(r, k) for k in MEASURES)
                     + f" | {r['jitter']:.3f} | {r['pulses_per_cycle']:.2f} | " + ' | '.join(diffs) + ' |')
    lines += ['', '| case | DOFs per fold | coordinates per fold | µs per step | ratio to full 3D | '
              'real-time factor at 44.1 kHz |', '|---|---|---|---|---|---|']
    base = costs[0][1]['us_per_step']
    for label, b in costs:
        lines.append(f"| {label} | {b['dofs_per_fold']} | {b['coordinates_per_fold']} | {b['us_per_step']:.0f} | "
                     f"{b['us_per_step'] / base:.3f} | {b['real_time_factor_44k1']:.4f} |")
    with open(os.path.join(OUT, 'report.md'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


if __name__ == '__main__':
    main()
