"""A pair with a polyp on one fold co-simulates through FMPy (2D full-order:
the section through the polyp's centre), its wetted surface moved by the
polyp; a polyp off the fold is refused at initialization, not a crash."""
import numpy as np
from fmpy import simulate_fmu

import fmu_slaves

POLYP = {'left.polyp': True, 'left.polyp.B': 1.0e-3, 'left.polyp.C': 0.3e-3}  # A: the default 1.5 mm


def run(fmu_path, **extra):
    return simulate_fmu(fmu_path, stop_time=0.05, output_interval=1e-4,
                        start_values={'p_sub': 800.0, **extra},
                        output=['Q', 'A_min', 'gap_min', 'left.probe_ux', 'right.probe_ux'])


def test_a_pair_with_a_polyp_on_the_left_fold_co_simulates(fmu_path):
    healthy = run(fmu_path)
    polyp = run(fmu_path, **POLYP)
    for name in ['Q', 'A_min', 'left.probe_ux', 'right.probe_ux']:
        assert np.all(np.isfinite(polyp[name])), name
    # At rest (t = 0: the static contact state, no flow yet) the polyp, C = 0.3 mm
    # high at the closest approach and A = 1.5 mm long, narrows the adducted
    # glottis where it stands: each slice's smallest gap falls by at most the
    # polyp's height at its z, h_j = C sqrt(1 - ((z_j - z0)/A)^2), and contact only
    # pushes the folds apart, so the area falls by at most sum_j w_j h_j (a ridge
    # along the whole fold, as the section alone would be, would take C L).
    a, c, n = 1.5e-3, 0.3e-3, 16
    length = 0.016 * (1 - 0.04)  # fold_length (1 + elongation), the defaults
    z = (np.arange(n) + 0.5) * length / n
    h = c * np.sqrt(np.clip(1 - ((z - length / 2) / a) ** 2, 0, None))
    narrowing = healthy['A_min'][0] - polyp['A_min'][0]
    assert 0 < narrowing <= np.sum(length / n * h) + 1e-15, (narrowing, np.sum(length / n * h))
    # The folds move, and differently: the polyp fold is heavier at the glottis.
    late = polyp['time'] > 0.025
    assert np.ptp(polyp['Q'][late]) > 1e-6
    assert not np.allclose(polyp['left.probe_ux'], polyp['right.probe_ux'])


def test_a_polyp_off_the_fold_is_refused_at_initialization(fmu_path, tmp_path):
    unpacked = fmu_slaves.unpack('VocalFold', tmp_path)
    # Centre at x < 0: off the medial surface.
    fmu_slaves.refused_at_initialization(unpacked, booleans={'left.polyp': True},
                                         reals={'left.polyp.x_offset': -0.005})
