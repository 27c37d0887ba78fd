"""Issue 6: how the default 2D fold converges when only its interior is refined. The
fold-air interface is held at the default mesh's 17 stations (`interface_size = 3e-4`;
README, Reduced folds), so flow, loads and contact are discretised alike at every level
and what changes is the elasticity behind them. Full-order fold, 800 Pa, 0.5 s runs
measured over the last 0.3 s, element sizes 0.3, 0.2, 0.15, 0.1, 0.075 mm; for each
measure, the change from level to level, the observed order of convergence from the
three finest levels, p = log2(|m(h1) - m(h2)| / |m(h2) - m(h3)|) / log2(h1/h2) where the
ratios are 2 (0.3 : 0.15 : 0.075 mm), and the Richardson estimate m(h3) + (m(h3) - m(h2)) /
(2^p - 1) when p > 0.3 (none otherwise).

    python tests/python/interior_convergence.py     # about 10 minutes on two cores

Writes results/interface/interior.csv, interior.md and interior.png.
"""
import concurrent.futures as cf
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
from interface_study import OUT, pinned_bench  # noqa: E402
from reduction_study import MEASURES  # noqa: E402
from source_study import simulate  # noqa: E402

SIZES = [3e-4, 2e-4, 1.5e-4, 1e-4, 7.5e-5]
INTERFACE = 3e-4
P_SUB = 800.0


def richardson(values):
    """Observed order and extrapolated value from sizes h, h/2, h/4 (or None)."""
    a, b, c = values
    if b == c or a == b:
        return None, None
    p = math.log2(abs(a - b) / abs(b - c))
    if not p > 0.3:
        return p, None
    return p, c + (c - b) / (2 ** p - 1)


def main():
    os.makedirs(OUT, exist_ok=True)
    cases = [{'mesh_size': h, 'interface_size': INTERFACE} for h in SIZES]
    with cf.ThreadPoolExecutor(2) as ex:
        futs = [ex.submit(simulate, s, P_SUB, tag=f'interior_{i}', out_dir=OUT) for i, s in enumerate(cases)]
        rows = []
        for h, s, f in zip(SIZES, cases, futs):
            m = f.result()
            b = pinned_bench(s, 0.002)
            row = {'mesh_size_m': h, 'interface_size_m': INTERFACE, 'dofs_per_fold': b['dofs_per_fold'],
                   'us_per_step': b['us_per_step'], **{k: m.get(k) for k in MEASURES + (
                       'pulses_per_cycle', 'jitter', 'wall_s')}, 'error': m.get('error', '')}
            rows.append(row)
            print(f"{h * 1e3:.3f} mm: {row['dofs_per_fold']} DOFs a fold,",
                  m.get('error') or f"F0 {m['F0_Hz']:.2f} Hz, mean {m['mean_flow_cm3_s']:.1f}, "
                  f"AC {m['ac_flow_cm3_s']:.0f}, CQ {m['closed_quotient']:.3f}, MFDR {m['mfdr_L_s2']:.0f}",
                  flush=True)
    with open(os.path.join(OUT, 'interior.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    ok = all(not r['error'] for r in rows)
    lines = ['# The default fold with its interior refined at a fixed interface (issue 6)', '',
             f'{P_SUB:.0f} Pa, full order, interface_size {INTERFACE} m, 0.5 s runs over the last 0.3 s.', '',
             '| mesh_size [mm] | DOFs a fold | F0 [Hz] | mean [cm³/s] | AC [cm³/s] | CQ | MFDR [L/s²] | pulses | jitter |',
             '|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        if r['error']:
            lines.append(f"| {r['mesh_size_m'] * 1e3:.3f} | {r['dofs_per_fold']} | {r['error']} | | | | | | |")
            continue
        lines.append(f"| {r['mesh_size_m'] * 1e3:.3f} | {r['dofs_per_fold']} | {r['F0_Hz']:.2f} | "
                     f"{r['mean_flow_cm3_s']:.1f} | {r['ac_flow_cm3_s']:.0f} | {r['closed_quotient']:.3f} | "
                     f"{r['mfdr_L_s2']:.0f} | {r['pulses_per_cycle']:.2f} | {100 * r['jitter']:.1f} % |")
    if ok:
        by_h = {r['mesh_size_m']: r for r in rows}
        lines += ['', '| measure | observed order (0.3 : 0.15 : 0.075 mm) | Richardson estimate | '
                  'default mesh against it |', '|---|---|---|---|']
        for k in MEASURES:
            if k == 'closed_quotient':
                continue
            p, est = richardson([by_h[h][k] for h in (3e-4, 1.5e-4, 7.5e-5)])
            if est is None:
                lines.append(f"| {k} | {'n/a' if p is None else f'{p:.2f}'} | none | |")
            else:
                lines.append(f"| {k} | {p:.2f} | {est:.4g} | {100 * (by_h[3e-4][k] / est - 1):+.1f} % |")
        plot(rows)
    with open(os.path.join(OUT, 'interior.md'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))


def plot(rows):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.4))
    h = [r['mesh_size_m'] * 1e3 for r in rows]
    for ax, (k, label) in zip(axes, [('F0_Hz', 'F0 [Hz]'), ('mean_flow_cm3_s', 'mean flow [cm³/s]'),
                                     ('ac_flow_cm3_s', 'AC flow [cm³/s]'), ('mfdr_L_s2', 'MFDR [L/s²]')]):
        ax.plot(h, [r[k] for r in rows], 'o-')
        ax.set_xscale('log')
        ax.set_xlabel('mesh_size [mm] (interface 0.3 mm)')
        ax.set_title(label)
        ax.invert_xaxis()
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, 'interior.png'), dpi=120)


if __name__ == '__main__':
    main()
