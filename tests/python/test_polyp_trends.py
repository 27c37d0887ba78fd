"""The thesis's trend that the model misses (the others are asserted in
tests/polyp_trends.rs): a small, stiff polyp can raise ω₁ above the healthy
fold. Measured through the CLI at the modal study's default 3D mesh, against
the healthy fold meshed for the same footprint."""
import json
import subprocess

import pytest


def first_frequency(cli_path, tmp_path, healthy):
    out = tmp_path / ('healthy' if healthy else 'polyp')
    cmd = [cli_path, 'modal', '--dim', '3', '--modes', '4', '--json-only', '--out-dir', str(out),
           '--set', 'left.polyp=true', '--set', 'left.polyp.A=0.0005', '--set', 'left.polyp.B=0.0005',
           '--set', 'left.polyp.C=0.0005', '--set', 'left.polyp.alpha=5']
    subprocess.run(cmd + (['--healthy-reference'] if healthy else []), check=True,
                   capture_output=True)
    return json.loads((out / 'modes.json').read_text())['frequencies_hz']


@pytest.mark.xfail(strict=True, reason='the 0.5 mm, alpha_P = 5 polyp lowers f1 by 0.25 Hz '
                   '(its f4 rises by 0.28 Hz): the added stiffness never outweighs the mass in f1')
def test_a_small_stiff_polyp_raises_the_first_frequency(cli_path, tmp_path):
    polyp = first_frequency(cli_path, tmp_path, healthy=False)
    healthy = first_frequency(cli_path, tmp_path, healthy=True)
    assert polyp[0] > healthy[0]
