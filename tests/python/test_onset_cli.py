"""`vocalfold onset --find-onset --check-modes N` repeats the march in a larger basis and
says whether the onset has converged in it: a truncated basis can have a spurious root
(README, Onset analysis)."""
import json
import subprocess


def onset(cli_path, *args):
    r = subprocess.run([cli_path, 'onset', '--json', *args], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_the_check_flags_the_80_mode_basis_spurious_root_of_the_default(cli_path):
    # The adducted default: 80 Craig-Bampton modes give a high-frequency root far below
    # the converged onset (788 Pa, 149.5 Hz at 160, 200 and 320 modes).
    out = onset(cli_path, '--find-onset', '1000', '--modes', '80', '--check-modes', '160')
    assert out['agree'] is False, out
    assert out['frequency_hz'] > 500 and out['onset_pressure_pa'] < 500, out
    assert abs(out['check']['frequency_hz'] - 149.5) < 1.5 and abs(out['check']['onset_pressure_pa'] - 788) < 10


def test_the_check_agrees_where_the_basis_has_converged(cli_path):
    # Open folds (no contact at the static state): 80 and 160 modes give one onset.
    out = onset(cli_path, '--find-onset', '600', '--modes', '80', '--check-modes', '160', '--set', 'rest_gap=1e-4')
    assert out['agree'] is True, out
    assert abs(out['onset_pressure_pa'] - out['check']['onset_pressure_pa']) <= 0.05 * out['check']['onset_pressure_pa']


def test_separation_at_the_narrowest_point_is_analysed_not_hung(cli_path):
    # gamma_sep = 1, its declared lower bound, on open folds whose narrowest part is the
    # default profile's flat strip: the flow's separation point was 0/0 there, the
    # linearized forces NaN, and nalgebra's unbounded Schur iteration never returned
    # (it ran for minutes). The static flow is then A_min sqrt(2 P_sub / rho) of each
    # slice, finite, and the eigenvalues come back.
    out = onset(cli_path, '--p-sub', '300', '--set', 'gamma_sep=1', '--set', 'rest_gap=1e-4')
    assert out['q'] > 0 and all(m['growth'] == m['growth'] for m in out['modes']), out


def test_the_flow_couples_the_low_pair_for_flutter_only_with_the_lower_constriction(cli_path):
    # The lowest structural modes 2 and 3 are the fold's lateral translation and its
    # rotation (convergent-divergent) in both set-ups (README, Calibration, "Why the flow
    # did not drive the fundamental"). The flow's coupling of the two, J_23 J_32, is
    # positive on the default profile (opened 0.1 mm, 300 Pa): the pair repels, and only
    # cover modes flutter; with the closest approach in the lower quarter it is negative,
    # and the pair merges into the fold's ~130 Hz flutter.
    from source_presets import LOWER_CONSTRICTION, cli_settings

    def coupling(*sets):
        out = onset(cli_path, '--p-sub', '300', '--basis', 'modes', '--modes', '40', '--coupling', '3', *sets)
        j = out['coupling']
        return j[1][2] * j[2][1], out
    default, d = coupling('--set', 'rest_gap=1e-4')
    lower, l = coupling(*cli_settings(LOWER_CONSTRICTION))
    print(d['basis_hz'], default, l['basis_hz'], lower)
    assert default > 0 and lower < 0
    assert max(m['growth'] for m in d['modes'] if m['f'] < 150) < -15  # the pair keeps its damping
    assert max(m['growth'] for m in l['modes'] if m['f'] < 150) > -10  # the pair's damping split
