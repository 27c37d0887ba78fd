"""ω₁..ω₄ of the 3D fold with a polyp and of the healthy fold on the same
meshes, as the mesh is refined (section size h, z-size 2h, the polyp's 16
footprint intervals), and the polyp's mesh mass against (2/3)πABCρ:

    .venv/bin/python tests/python/polyp_convergence.py [--sizes 1.2e-3 8e-4 ...]

writes results/polyp-convergence/convergence.csv and convergence.png. With
--footprint instead: at the default mesh (0.45 mm / 1 mm), the shifts Δω₁..Δω₄
against the healthy fold on the same mesh as the footprint's intervals grow
(4 → 32, the fold refined with them), for a few of the factorial's polyps, and
the same polyps tied to the unrefined fold (`--polyp-mesh tied`), stiff (their
α_P) and soft (α_P = 0.1): footprint.csv and footprint.png, about 9 minutes (80
modal runs, one at a time)."""
import argparse
import csv
import json
import os
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# VOCALFOLD_EXE: another build (a copy, so that a long run survives a rebuild).
EXE = Path(os.environ.get('VOCALFOLD_EXE', ROOT / 'target' / 'release' / 'vocalfold'))
POLYP = {'A': 1.0e-3, 'B': 1.0e-3, 'C': 1.0e-3, 'c': 1.17e-3, 'alpha': 3.0}


def modes(h, healthy, polyp=POLYP, z=None, extra=()):
    with tempfile.TemporaryDirectory() as out:
        cmd = [str(EXE), 'modal', '--dim', '3', '--modes', '4', '--json-only', '--out-dir', out,
               '--mesh-size', repr(h), '--z-size', repr(z or 2 * h), '--set', 'left.polyp=true',
               *extra]
        cmd += [a for k, v in polyp.items() for a in ('--set', f'left.polyp.{k}={v!r}')]
        subprocess.run(cmd + (['--healthy-reference'] if healthy else []), check=True,
                       capture_output=True)
        return json.loads(Path(out, 'modes.json').read_text())


# Polyps of the factorial's states (A, B, C, c in m; α_P): a small stiff one, a
# tall thin one, a wide tall one, a long flat one and a mid-sized one.
FOOTPRINT_POLYPS = [
    {'A': 0.5e-3, 'B': 0.5e-3, 'C': 0.5e-3, 'c': 0.0, 'alpha': 5.0},
    {'A': 2.5e-3, 'B': 0.5e-3, 'C': 2.5e-3, 'c': 2.3e-3, 'alpha': 4.0},
    {'A': 0.5e-3, 'B': 2.5e-3, 'C': 3.5e-3, 'c': 0.0, 'alpha': 5.0},
    {'A': 3.5e-3, 'B': 1.5e-3, 'C': 0.5e-3, 'c': 1.17e-3, 'alpha': 5.0},
    {'A': 1.5e-3, 'B': 1.5e-3, 'C': 1.5e-3, 'c': 1.17e-3, 'alpha': 3.0},
]
FOOTPRINT_INTERVALS = [4, 8, 16, 24, 32]


def footprint(out):
    """The shifts against the footprint's resolution, and the tied comparison."""
    h, z = 4.5e-4, 1.0e-3
    rows = []

    def add(polyp, label, intervals, extra):
        args = ['--polyp-intervals', str(intervals), *extra]
        p, q = modes(h, False, polyp, z, args), modes(h, True, polyp, z, args)
        rows.append({**polyp, 'mesh': label, 'intervals': intervals, 'dofs': p['dofs'],
                     **{f'df{i + 1}_hz': a - b for i, (a, b) in
                        enumerate(zip(p['frequencies_hz'], q['frequencies_hz']))}})
        r = rows[-1]
        print(f"{polyp} {label} {intervals}: {r['dofs']} DOFs, shifts "
              + ' '.join(f"{r[f'df{i}_hz']:+.3f}" for i in range(1, 5)), flush=True)

    for polyp in FOOTPRINT_POLYPS:
        for n in FOOTPRINT_INTERVALS:
            add(polyp, 'matched', n, [])
        add(polyp, 'tied', 16, ['--polyp-mesh', 'tied'])
        soft = dict(polyp, alpha=0.1)
        add(soft, 'matched', 16, [])
        add(soft, 'tied', 16, ['--polyp-mesh', 'tied'])
    with open(out / 'footprint.csv', 'w', newline='') as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for polyp in FOOTPRINT_POLYPS:
        rs = [r for r in rows if r['mesh'] == 'matched' and r['alpha'] == polyp['alpha']
              and all(r[k] == polyp[k] for k in 'ABCc')]
        ax.plot([r['intervals'] for r in rs], [r['df1_hz'] for r in rs], 'o-',
                label='A, B, C = {:.1f}, {:.1f}, {:.1f} mm, α {:.0f}'.format(
                    polyp['A'] * 1e3, polyp['B'] * 1e3, polyp['C'] * 1e3, polyp['alpha']))
    ax.set_xlabel('intervals across the footprint (the fold refined with them)')
    ax.set_ylabel('Δω₁ against the healthy fold [Hz]')
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / 'footprint.png', dpi=120)
    print(f'wrote {out}/footprint.csv, footprint.png')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--sizes', type=float, nargs='+', default=[1.2e-3, 8e-4, 6e-4, 4.5e-4, 3.5e-4])
    ap.add_argument('--out', type=Path, default=ROOT / 'results' / 'polyp-convergence')
    ap.add_argument('--footprint', action='store_true',
                    help='the shifts against the footprint resolution and the tied mesh')
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    if a.footprint:
        return footprint(a.out)
    rows = []
    for h in a.sizes:
        p, q = modes(h, False), modes(h, True)
        rows.append({'mesh_size_m': h, 'z_size_m': 2 * h, 'dofs_polyp': p['dofs'],
                     'dofs_healthy': q['dofs'],
                     **{f'f{i + 1}_polyp_hz': f for i, f in enumerate(p['frequencies_hz'])},
                     **{f'f{i + 1}_healthy_hz': f for i, f in enumerate(q['frequencies_hz'])},
                     'mass_mesh_over_nominal': p['polyp']['mass_mesh_kg'] /
                     p['polyp']['mass_two_thirds_pi_abc_rho_kg']})
        print(rows[-1])
    with open(a.out / 'convergence.csv', 'w', newline='') as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for kind in ('polyp', 'healthy'):
        ax.plot([r[f'dofs_{kind}'] for r in rows], [r[f'f1_{kind}_hz'] for r in rows], 'o-',
                label=f'ω₁, {kind} fold')
    ax.set_xscale('log')
    ax.set_xlabel('DOFs')
    ax.set_ylabel('f₁ [Hz]')
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out / 'convergence.png', dpi=120)
    print(f'wrote {a.out}/convergence.csv, convergence.png')


if __name__ == '__main__':
    main()
