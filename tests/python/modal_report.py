"""Plots of the modal study: results/modal/convergence.png (the first four 3D
frequencies against DOFs, as the thesis's Fig. 2.12) from convergence.csv.
Usage: python tests/python/modal_report.py [results/modal]
"""
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt


def main(folder):
    d = np.genfromtxt(os.path.join(folder, 'convergence.csv'), delimiter=',', names=True)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k in range(1, 5):
        ax.plot(d['dofs'], d[f'f{k}_hz'], 'o-', label=f'mode {k}')
    ax.set_xscale('log')
    ax.set_xlabel('degrees of freedom')
    ax.set_ylabel('natural frequency [Hz]')
    ax.set_title('3D vocal fold (linear tetrahedra): convergence of the first four modes')
    ax.grid(True, which='both', alpha=0.3)
    ax.legend()
    fig.tight_layout()
    out = os.path.join(folder, 'convergence.png')
    fig.savefig(out, dpi=110)
    print('wrote', out)


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..', '..', 'results', 'modal'))
