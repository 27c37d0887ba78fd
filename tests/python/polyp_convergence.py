"""ω₁..ω₄ of the 3D fold with a polyp and of the healthy fold on the same
meshes, as the mesh is refined (section size h, z-size 2h, the polyp's 16
footprint intervals), and the polyp's mesh mass against (2/3)πABCρ:

    .venv/bin/python tests/python/polyp_convergence.py [--sizes 1.2e-3 8e-4 ...]

writes results/polyp-convergence/convergence.csv and convergence.png."""
import argparse
import csv
import json
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXE = ROOT / 'target' / 'release' / 'vocalfold'
POLYP = {'A': 1.0e-3, 'B': 1.0e-3, 'C': 1.0e-3, 'c': 1.17e-3, 'alpha': 3.0}


def modes(h, healthy):
    with tempfile.TemporaryDirectory() as out:
        cmd = [str(EXE), 'modal', '--dim', '3', '--modes', '4', '--json-only', '--out-dir', out,
               '--mesh-size', repr(h), '--z-size', repr(2 * h), '--set', 'left.polyp=true']
        cmd += [a for k, v in POLYP.items() for a in ('--set', f'left.polyp.{k}={v!r}')]
        subprocess.run(cmd + (['--healthy-reference'] if healthy else []), check=True,
                       capture_output=True)
        return json.loads(Path(out, 'modes.json').read_text())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--sizes', type=float, nargs='+', default=[1.2e-3, 8e-4, 6e-4, 4.5e-4, 3.5e-4])
    ap.add_argument('--out', type=Path, default=ROOT / 'results' / 'polyp-convergence')
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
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
