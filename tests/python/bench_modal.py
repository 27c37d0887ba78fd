"""Benchmark (not a test): time to the first 10 modes of the 3D fold, vocalfold's
shift-invert Lanczos on faer's sparse Cholesky against
scipy.sparse.linalg.eigsh(K, k=10, M=M, sigma=0) on the matrices vocalfold exports,
side by side in one script, at about 7,300 and about 50,000 DOFs.
Writes results/bench_modal.json. Usage: python tests/python/bench_modal.py
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy
import scipy.io
import scipy.sparse.linalg

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
CLI = os.path.join(ROOT, 'target', 'release', 'vocalfold')
CASES = [('about 7,300 DOFs', 4.5e-4, 1.0e-3), ('about 50,000 DOFs', 2.3e-4, 4.6e-4)]


def main():
    report = []
    for label, h, z in CASES:
        with tempfile.TemporaryDirectory() as d:
            subprocess.run([CLI, 'modal', '--dim', '3', '--modes', '10', '--mesh-size', str(h), '--z-size', str(z),
                            '--out-dir', d, '--export-matrices', d], check=True, stdout=subprocess.DEVNULL)
            ours = json.load(open(os.path.join(d, 'modes.json')))
            K = scipy.io.mmread(os.path.join(d, 'K.mtx')).tocsc()
            M = scipy.io.mmread(os.path.join(d, 'M.mtx')).tocsc()
        t = time.perf_counter()
        vals = scipy.sparse.linalg.eigsh(K, k=10, M=M, sigma=0, which='LM', return_eigenvectors=False)
        scipy_s = time.perf_counter() - t
        f_scipy = np.sort(np.sqrt(vals)) / (2 * np.pi)
        f_ours = np.array(ours['frequencies_hz'])
        row = {
            'case': label, 'dofs': ours['dofs'], 'mesh_size_m': h, 'z_size_m': z,
            'vocalfold_seconds': ours['solve_seconds'], 'scipy_seconds': scipy_s,
            'speedup_vs_scipy': scipy_s / ours['solve_seconds'],
            'max_relative_frequency_difference': float(np.max(np.abs(f_ours - f_scipy) / f_scipy)),
            'frequencies_hz': f_ours.tolist(),
        }
        report.append(row)
        print(f"{label}: {row['dofs']} DOFs, vocalfold {row['vocalfold_seconds']:.3f} s, scipy {scipy_s:.3f} s, "
              f"ratio {row['speedup_vs_scipy']:.2f}x, frequencies agree to {row['max_relative_frequency_difference']:.1e}")
    out = os.path.join(ROOT, 'results', 'bench_modal.json')
    os.makedirs(os.path.dirname(out), exist_ok=True)
    json.dump({'scipy': scipy.__version__, 'numpy': np.__version__, 'cases': report}, open(out, 'w'), indent=2)
    print('wrote', out)


if __name__ == '__main__':
    sys.exit(main())
