"""Issue 9: the reduced fold (reduction = 1) against the full-order fold at the same mesh
and parameters. For each subglottal pressure and basis size, the source measures over
the last 0.3 s of a 0.5 s run and their differences from the full-order run, beside the
full model's own noise floor (the same run with p_sub changed by 1e-9 relative); then
the cost of a step (`vocalfold bench`, all cases in this one script, as ratios to the
full-order step). Writes results/reduction/ (table.csv, bench.csv, report.md; with
--reduction 2, the Craig-Bampton basis, table-2.csv, bench-2.csv, report-2.md).

    python tests/python/reduction_study.py [--reduction 1|2] [--modes 10 20 40 80 160] [--pressures 700 800 900]
"""
import argparse
import concurrent.futures as cf
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
from source_study import EXE, ROOT, simulate  # noqa: E402

OUT = os.path.join(ROOT, 'results', 'reduction')  # report-<reduction>.md beside the others
MEASURES = ('F0_Hz', 'mean_flow_cm3_s', 'ac_flow_cm3_s', 'closed_quotient', 'mfdr_L_s2')
# Issue 9's tolerances: relative for F0, mean flow, AC flow, MFDR; absolute for CQ.
TOLERANCE = {'F0_Hz': 0.01, 'mean_flow_cm3_s': 0.02, 'ac_flow_cm3_s': 0.03,
             'closed_quotient': 0.03, 'mfdr_L_s2': 0.05}


def difference(m, ref, key):
    if key == 'closed_quotient':
        return m[key] - ref[key]
    return (m[key] - ref[key]) / ref[key] if ref[key] else float('nan')


def meets(err, floor, key):
    return abs(err) <= max(TOLERANCE[key], abs(floor))


def bench(settings, duration=0.1, out_dir=OUT):
    """`vocalfold bench` of one case: its JSON report."""
    path = os.path.join(out_dir, 'bench_tmp.json')
    args = [EXE, 'bench', '--duration', str(duration), '--out', path]
    for k, v in settings.items():
        args += ['--set', f'{k}={v}']
    subprocess.run(args, check=True, capture_output=True)
    with open(path) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--modes', type=int, nargs='+', default=[10, 20, 40, 80, 160])
    ap.add_argument('--pressures', type=float, nargs='+', default=[700.0, 800.0, 900.0])
    ap.add_argument('--reduction', type=int, default=1, choices=[1, 2],
                    help='1 modal truncation augmentation, 2 Craig-Bampton')
    ap.add_argument('--set', action='append', default=[], metavar='NAME=VALUE',
                    help='settings common to every case (e.g. mesh_size=1.5e-4)')
    a = ap.parse_args()
    common = dict(s.split('=', 1) for s in a.set)
    os.makedirs(OUT, exist_ok=True)
    cases = []
    for p in a.pressures:
        cases.append(('full', 0, p, dict(common)))
        cases.append(('full, p_sub × (1 + 1e-9)', 0, p * (1 + 1e-9), dict(common)))
        for n in a.modes:
            cases.append((f'reduced {n}', n, p, dict(common, reduction=a.reduction, n_modes=n)))
    with cf.ThreadPoolExecutor(2) as ex:
        futs = [ex.submit(simulate, s, p, tag=f'red_{i}', out_dir=OUT) for i, (_, _, p, s) in enumerate(cases)]
        results = []
        for i, (case, f) in enumerate(zip(cases, futs)):
            results.append(f.result())
            print(f'[{i + 1}/{len(cases)}] {case[0]} at {case[2]:.0f} Pa:',
                  results[-1].get('error') or f"F0 {results[-1]['F0_Hz']:.2f} Hz", flush=True)
    rows = []
    for p in a.pressures:
        idx = [i for i, c in enumerate(cases) if abs(c[2] - p) <= 1e-6 * p]
        ref, floor_run = results[idx[0]], results[idx[1]]
        floor = {k: difference(floor_run, ref, k) for k in MEASURES}
        for i in idx[2:]:
            m, (label, n, _, _) = results[i], cases[i]
            row = {'p_sub_Pa': p, 'n_modes': n}
            if 'error' in m:
                row['error'] = m['error']
            else:
                for k in MEASURES:
                    row[k] = m[k]
                    row['full_' + k] = ref[k]
                    row['diff_' + k] = difference(m, ref, k)
                    row['floor_' + k] = floor[k]
                row['meets_all'] = all(meets(row['diff_' + k], floor[k], k) for k in MEASURES)
            rows.append(row)
    keys = sorted({k for r in rows for k in r}, key=lambda k: (k not in rows[0], k))
    suffix = '' if a.reduction == 1 else f'-{a.reduction}'
    with open(os.path.join(OUT, f'table{suffix}.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    # Cost of a step, every case in this one script (ratios are what to compare).
    costs = [('full', 0, bench(dict(common)))]
    for n in a.modes:
        costs.append((f'reduced {n}', n, bench(dict(common, reduction=a.reduction, n_modes=n))))
    base = costs[0][2]['us_per_step']
    with open(os.path.join(OUT, f'bench{suffix}.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['case', 'n_modes', 'coordinates_per_fold', 'us_per_step', 'ratio_to_full', 'real_time_factor_44k1'])
        for label, n, b in costs:
            w.writerow([label, n, b['coordinates_per_fold'], f"{b['us_per_step']:.2f}",
                        f"{b['us_per_step'] / base:.3f}", f"{b['real_time_factor_44k1']:.3f}"])
    report(rows, costs, a, common)


def report(rows, costs, a, common):
    lines = [f"# Reduced fold ({'modal truncation augmentation' if a.reduction == 1 else 'Craig-Bampton'}) against full order", '',
             f'Settings common to every case: {common or "defaults"}. Differences: relative for F0, '
             'mean flow, AC flow and MFDR, absolute for the closed quotient; the noise floor '
             '(full model, p_sub × (1 + 1e-9)) in brackets. Tolerances (issue 9): F0 1 %, '
             'mean 2 %, AC 3 %, CQ 0.03, MFDR 5 % (or the noise floor where larger).', '',
             '| p_sub [Pa] | n_modes | F0 | mean flow | AC flow | CQ | MFDR | all met |',
             '|---|---|---|---|---|---|---|---|']
    for r in rows:
        if 'error' in r:
            lines.append(f"| {r['p_sub_Pa']:.0f} | {r['n_modes']} | {r['error']} | | | | | no |")
            continue
        cells = []
        for k in MEASURES:
            if k == 'closed_quotient':
                cells.append(f"{r['diff_' + k]:+.3f} [{r['floor_' + k]:+.3f}]")
            else:
                cells.append(f"{100 * r['diff_' + k]:+.2f} % [{100 * r['floor_' + k]:+.2f} %]")
        lines.append(f"| {r['p_sub_Pa']:.0f} | {r['n_modes']} | " + ' | '.join(cells)
                     + f" | {'yes' if r['meets_all'] else 'no'} |")
    lines += ['', 'Full-order measures:', '']
    for p in a.pressures:
        r = next(x for x in rows if x['p_sub_Pa'] == p and 'error' not in x)
        lines.append(f"- {p:.0f} Pa: F0 {r['full_F0_Hz']:.2f} Hz, mean {r['full_mean_flow_cm3_s']:.1f} cm³/s, "
                     f"AC {r['full_ac_flow_cm3_s']:.1f} cm³/s, CQ {r['full_closed_quotient']:.3f}, "
                     f"MFDR {r['full_mfdr_L_s2']:.0f} L/s²")
    lines += ['', '| case | coordinates per fold | µs per step | ratio to full | real-time factor at 44.1 kHz |',
              '|---|---|---|---|---|']
    base = costs[0][2]['us_per_step']
    for label, n, b in costs:
        lines.append(f"| {label} | {b['coordinates_per_fold']} | {b['us_per_step']:.1f} | "
                     f"{b['us_per_step'] / base:.3f} | {b['real_time_factor_44k1']:.2f} |")
    name = 'report.md' if a.reduction == 1 else f'report-{a.reduction}.md'
    with open(os.path.join(OUT, name), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


if __name__ == '__main__':
    main()
