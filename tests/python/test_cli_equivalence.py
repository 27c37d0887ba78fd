"""`vocalfold simulate` runs the same model without FMI: its CSV equals the FMU's output."""
import subprocess

import numpy as np


def test_cli_output_equals_the_fmu_output(cli_path, default_run, tmp_path):
    out = tmp_path / 'cli.csv'
    subprocess.run([cli_path, 'simulate', '--stop-time', '0.3', '--step', '1e-4', '--p-sub', '800',
                    '--out', str(out), '--quiet'], check=True)
    cli = np.genfromtxt(out, delimiter=',', names=True, deletechars='')
    assert len(cli) == len(default_run)
    for name in default_run.dtype.names:
        np.testing.assert_array_equal(cli[name], default_run[name].astype(np.float64), err_msg=name)
