"""`vocalfold modal`: its files, and its frequencies against SciPy's eigsh on the
matrices it exports (a second, independent eigensolver)."""
import json
import os
import subprocess

import numpy as np
import scipy.io
import scipy.sparse.linalg


def run_modal(cli_path, out, *args):
    subprocess.run([cli_path, 'modal', '--out-dir', str(out), *args], check=True, stdout=subprocess.DEVNULL)
    return json.load(open(out / 'modes.json'))


def test_3d_frequencies_match_scipy_eigsh_on_the_exported_matrices(cli_path, tmp_path):
    ours = run_modal(cli_path, tmp_path, '--dim', '3', '--modes', '6', '--mesh-size', '6e-4', '--z-size', '1.2e-3',
                     '--export-matrices', str(tmp_path))
    K = scipy.io.mmread(tmp_path / 'K.mtx').tocsc()
    M = scipy.io.mmread(tmp_path / 'M.mtx').tocsc()
    assert K.shape == (ours['dofs'], ours['dofs'])
    vals = scipy.sparse.linalg.eigsh(K, k=6, M=M, sigma=0, return_eigenvectors=False)
    f = np.sort(np.sqrt(vals)) / (2 * np.pi)
    np.testing.assert_allclose(ours['frequencies_hz'], f, rtol=1e-8)
    # The mesh export maps the matrices back to nodes.
    dofs = np.genfromtxt(tmp_path / 'dofs.csv', delimiter=',', names=True)
    assert int(np.max(dofs['equation'])) + 1 == ours['dofs']
    nodes = np.genfromtxt(tmp_path / 'nodes.csv', delimiter=',', names=True)
    assert len(nodes) * 3 == len(dofs)


def test_modal_writes_json_vtu_and_png(cli_path, tmp_path):
    ours = run_modal(cli_path, tmp_path, '--dim', '2', '--modes', '4')
    assert len(ours['frequencies_hz']) == 4 and ours['ap_model'] == 'string'
    assert np.all(np.diff(ours['frequencies_hz']) >= 0)
    assert (tmp_path / 'modes.png').read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'
    vtu = (tmp_path / 'modes.vtu').read_text()
    assert 'Name="mode4"' in vtu and 'NumberOfComponents="3"' in vtu
