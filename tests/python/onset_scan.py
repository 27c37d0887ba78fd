"""Issue 6: the linear onset of random material sets, redone with the contact's stiffness.

The scans of earlier stops linearised without the penalty contact, so every adducted set
(folds touching at the static state) had its contacting medial nodes free and its onset
pressure and flutter frequency wrong (README, Onset analysis). This scan repeats them with
`vocalfold onset --find-onset P_MAX --basis craig-bampton --modes 160` (the basis in which
the default's onset is converged: 788 Pa, 149.5 Hz at CB 160 and 320). Sets are drawn
log-uniform / uniform from the published ranges of the large-strain search (README,
Calibration), the linear section. Then every set whose onset lies below 1 kPa at a
frequency in 90–160 Hz (the male range with a margin) is run in time, full order,
0.6 s at 1.1 × its onset pressure and at 800 Pa when that is above the onset, from rest
and from a slow start (p_sub ramped from 0 over 0.1 s), measured over the last 0.3 s: does
the low linear mode saturate on its own cycle, or is it captured by another? And the
same sets at 800 Pa from rest with the large-strain law (`large_deformation`, b = 0),
which holds the soft inferior medial surface where the linear section blows up.

    python tests/python/onset_scan.py [--count 100] [--seed 11] [--p-max 1200] [--sweep SET ...] [--posture SET ...]

About an hour on two cores for 100 sets (resumable: finished sets are read back from
results/source/onset_scan.csv). Writes results/source/onset_scan.csv, onset_scan_time.csv,
onset_scan.png and onset_scan.md (the counts and the time-domain table).
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import random
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from analysis import source_metrics  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
EXE = os.environ.get('VOCALFOLD_EXE', os.path.join(ROOT, 'target', 'release', 'vocalfold'))
OUT = os.path.join(ROOT, 'results', 'source')
LOW_BAND = (90.0, 160.0)  # Hz: the male range 100–150 Hz with a margin
LOW_ONSET = 1000.0  # Pa
STOP, WINDOW, T_RAMP = 0.6, 0.3, 0.1
CHECKED_BELOW = 300.0  # Hz: onsets checked in the 240-mode basis (the voice range and the default's kind)


def draw(rng):
    """One material set from the published ranges (README, Calibration)."""
    def log_uniform(a, b):
        return math.exp(rng.uniform(math.log(a), math.log(b)))
    return {
        'cover.E_p': round(log_uniform(300, 3000)), 'ligament.E_p': round(log_uniform(500, 4000)),
        'body.E_p': round(log_uniform(800, 8000)), 'cover.G_z': round(log_uniform(1000, 20000)),
        'ligament.G_z': round(log_uniform(2000, 40000)), 'body.G_z': round(log_uniform(3000, 40000)),
        'elongation': round(rng.uniform(-0.3, 0.1), 3), 'rest_gap': round(rng.uniform(-2e-4, 1e-4), 7),
        'rayleigh_beta': float(f'{rng.uniform(2e-5, 6e-5):.3g}'),
    }


def settings_args(settings):
    return [a for k, v in settings.items() for a in ('--set', f'{k}={v}')]


def find_onset(settings, p_max, modes):
    """(onset pressure [Pa] or '', its frequency [Hz] or '', why none) in a Craig–Bampton basis."""
    r = subprocess.run([EXE, 'onset', '--find-onset', str(p_max), '--basis', 'craig-bampton',
                        '--modes', str(modes), '--json', *settings_args(settings)], capture_output=True, text=True)
    if r.returncode != 0:
        return '', '', r.stderr.strip().splitlines()[-1][:120]
    out = json.loads(r.stdout.strip().splitlines()[-1])
    return out.get('onset_pressure_pa') or '', out.get('frequency_hz') or '', out.get('reason', '')


def checked(row):
    """Whether a set's onset gets the 240-mode check."""
    return row['onset_pa'] not in ('', None) and float(row['onset_pa']) < LOW_ONSET and \
        float(row['frequency_hz']) <= CHECKED_BELOW


def finished(row):
    return row.get('converged') not in (None, '') or ('converged' in row and not checked(row))


def onset(case):
    """The onset in the 160-mode basis; where it lies below LOW_ONSET at up to CHECKED_BELOW,
    checked by the same march in a 240-mode one (agreeing within 5 % in pressure and 2 % in
    frequency; the check costs about a minute a set). Some sets have a spurious high-frequency
    root in one basis that the time domain does not show. (The march matters: with contact
    the static state depends on the path, and one solved from rest at the onset pressure can
    be another equilibrium.)"""
    i, settings, p_max, row = case
    if row is None:
        p, f, note = find_onset(settings, p_max, 160)
        row = dict(set=i, **settings, onset_pa=p, frequency_hz=f, note=note)
    if not checked(row):
        return dict(row, onset_cb240_pa='', frequency_cb240_hz='', converged='')
    p, f, _ = find_onset(settings, p_max, 240)
    row = dict(row, onset_cb240_pa=p, frequency_cb240_hz=f)
    ok = p not in ('', None) and abs(float(p) - float(row['onset_pa'])) <= 0.05 * float(p) and \
        abs(float(f) - float(row['frequency_hz'])) <= 0.02 * float(f)
    return dict(row, converged=int(ok))


def in_time(case):
    """A full-order run (from rest or slowly started) measured over its last WINDOW."""
    i, settings, p, start, law = case
    tag = f'_e{settings["elongation"]}' if 'elongation' in settings else ''
    path = os.path.join(OUT, 'runs', f'onset_scan_{i}_{start}_{p:.0f}_{law}{tag}.csv')
    os.makedirs(os.path.dirname(path), exist_ok=True)
    args = [EXE, 'simulate', '--quiet', '--stop-time', str(STOP), '--p-sub', str(p), '--out', path]
    if start == 'ramp':
        args += ['--p-sub-ramp', str(T_RAMP)]
    if law == 'large-strain':
        args += ['--set', 'large_deformation=true']
    r = subprocess.run(args + settings_args(settings), capture_output=True, text=True)
    row = dict(set=i, start=start, p_sub=round(p, 1), law=law, elongation=settings.get('elongation'))
    if r.returncode != 0:
        return dict(row, error=r.stderr.strip().splitlines()[-1][:120] if r.stderr else 'failed')
    d = np.genfromtxt(path, delimiter=',', names=True, deletechars='')
    os.remove(path)
    m = source_metrics(d, STOP - WINDOW)
    return dict(row, **{k: m[k] for k in ('F0_Hz', 'mean_flow_cm3_s', 'ac_flow_cm3_s', 'closed_quotient',
                                          'mfdr_L_s2', 'pulses_per_cycle', 'jitter', 'probe_p2p_mm')})


def run_in_time(cases, rows, name):
    """Runs `in_time` on `cases`, two at a time, appending each row to `rows` and
    writing them all to results/source/`name` after each (resumable), with a line of
    progress per case."""
    with cf.ThreadPoolExecutor(2) as ex:
        for k, t in enumerate(ex.map(in_time, cases)):
            rows.append(t)
            print(f'[{k + 1}/{len(cases)}] set {t["set"]} ({t["law"]}) from {t["start"]} at {t["p_sub"]} Pa: ' +
                  (t['error'] if 'error' in t else
                   f'F0 {t["F0_Hz"]:.1f} Hz, AC {t["ac_flow_cm3_s"]:.0f}, mean {t["mean_flow_cm3_s"]:.0f}, '
                   f'CQ {t["closed_quotient"]:.2f}, {t["pulses_per_cycle"]:.2f} pulses, '
                   f'jitter {100 * t["jitter"]:.1f} %'), flush=True)
            write(name, rows)


def write(name, rows):
    keys = sorted({k for r in rows for k in r}, key=lambda k: (k not in rows[0], list(rows[0]).index(k)
                                                                if k in rows[0] else 0))
    with open(os.path.join(OUT, name), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)


def read(name):
    path = os.path.join(OUT, name)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


def plot(rows, timed):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    found = [r for r in rows if r['onset_pa'] not in ('', None)]
    ax.scatter([float(r['frequency_hz']) for r in found], [float(r['onset_pa']) for r in found],
               s=14, label='linear onset (Craig-Bampton 160)')
    ok = [t for t in timed if t.get('F0_Hz') not in (None, '') and float(t['ac_flow_cm3_s']) > 5]
    onset_of = {str(r['set']): float(r['onset_pa']) for r in found}
    ax.scatter([float(t['F0_Hz']) for t in ok], [onset_of[str(t['set'])] for t in ok], marker='x', s=30,
               color='C3', label='F0 in time (x at the set\'s onset)')
    ax.axvspan(100, 150, color='g', alpha=0.1, label='male F0 100-150 Hz')
    ax.axhspan(200, 600, color='b', alpha=0.06, label='onset 200-600 Pa')
    ax.set_xscale('log')
    ax.set_xlabel('frequency [Hz]')
    ax.set_ylabel('onset pressure [Pa]')
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, 'onset_scan.png'), dpi=120)


def summary(rows, timed):
    """results/source/onset_scan.md: the counts and the time-domain table README quotes."""
    found = [r for r in rows if r['onset_pa'] not in ('', None)]
    checked_rows = [r for r in found if checked(r)]
    agree = [r for r in checked_rows if str(r['converged']) == '1']
    bands = [(0, 100), (100, 150), (150, 200), (200, 300), (300, 1e9)]
    lines = ['# Onset scan (tests/python/onset_scan.py)', '',
             f'{len(rows)} sets; {len(found)} with an onset below the march\'s end; '
             f'{len(rows) - len(found)} without (no growth, or the static state lost first).', '',
             f'Checked in the 240-mode basis (onset < {LOW_ONSET:.0f} Pa, f <= {CHECKED_BELOW:.0f} Hz): '
             f'{len(agree)} of {len(checked_rows)} agree (5 % in pressure, 2 % in frequency).', '',
             '| onset frequency [Hz] | sets | of them onset 200-600 Pa |', '|---|---|---|']
    for lo, hi in bands:
        inside = [r for r in found if lo <= float(r['frequency_hz']) < hi]
        mid = [r for r in inside if 200 <= float(r['onset_pa']) <= 600]
        lines.append(f'| {lo:.0f}-{hi:.0f} | {len(inside)} | {len(mid)} |'.replace('-1000000000', '+'))
    lines += ['', '| set | onset [Pa] | f [Hz] | law | start | p_sub [Pa] | F0 [Hz] | AC [cm3/s] | mean [cm3/s] '
              '| CQ | MFDR [L/s2] | pulses | jitter | note |', '|' + '---|' * 14]
    by_set = {str(r['set']): r for r in rows}
    for t in sorted(timed, key=lambda t: (int(t['set']), t.get('law', ''), float(t['p_sub']), t['start'])):
        r = by_set[str(t['set'])]
        head = f"| {t['set']} | {float(r['onset_pa']):.0f} | {float(r['frequency_hz']):.1f} | {t.get('law') or 'linear'} " \
               f"| {t['start']} | {float(t['p_sub']):.0f} |"
        if t.get('error'):
            lines.append(head + ' | | | | | | | | ' + t['error'][:60] + ' |')
        else:
            lines.append(head + ' ' + ' | '.join(f'{float(t[k]):.{d}f}' for k, d in (
                ('F0_Hz', 1), ('ac_flow_cm3_s', 0), ('mean_flow_cm3_s', 0), ('closed_quotient', 2),
                ('mfdr_L_s2', 0), ('pulses_per_cycle', 2))) + f" | {100 * float(t['jitter']):.1f} % | |")
    with open(os.path.join(OUT, 'onset_scan.md'), 'w') as f:
        f.write('\n'.join(lines) + '\n')


SWEEP_PRESSURES = [300, 400, 500, 600, 800, 1000, 1200, 1400, 1700, 2000]  # Pa


def sweep(sets, chosen):
    """F0 and the flow against p_sub from rest for chosen sets (issue 6's pressure sweep):
    does the low mode's cycle stay as the pressure rises, and does its pitch rise?"""
    rows = read('onset_scan_sweep.csv')
    have = {(int(t['set']), float(t['p_sub']), t['law']) for t in rows}
    cases = [(i, sets[i], float(p), 'rest', law) for i in chosen for law in ('linear', 'large-strain')
             for p in SWEEP_PRESSURES if (i, float(p), law) not in have]
    run_in_time(cases, rows, 'onset_scan_sweep.csv')


POSTURES = [-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]  # elongation: Titze & Story 2002's range (README, Calibration)


def posture(sets, chosen, p_sub):
    """F0 and the flow against the elongation at `p_sub` from rest for chosen sets, with the
    large-strain law (issue 6's posture control: F0 should span 90–200 Hz): does the set's
    cycle follow the tension the way the string model says? Writes
    results/source/onset_scan_posture.csv (resumable) and onset_scan_posture.png."""
    rows = read('onset_scan_posture.csv')
    have = {(int(t['set']), float(t['elongation']), float(t['p_sub'])) for t in rows}
    cases = [(i, dict(sets[i], elongation=e), float(p_sub), 'rest', 'large-strain')
             for i in chosen for e in POSTURES if (i, e, float(p_sub)) not in have]
    run_in_time(cases, rows, 'onset_scan_posture.csv')
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for i in chosen:
        pts = sorted((float(t['elongation']), float(t['F0_Hz'])) for t in rows
                     if int(t['set']) == i and float(t['p_sub']) == float(p_sub)
                     and t.get('F0_Hz') not in (None, '') and float(t['ac_flow_cm3_s']) > 5)
        if pts:
            ax.plot(*zip(*pts), 'o-', label=f'set {i}, {p_sub:.0f} Pa, large strain')
    ax.axhspan(90, 200, color='g', alpha=0.1, label='issue 6: F0 to span 90-200 Hz')
    ax.set_xlabel('elongation [1]')
    ax.set_ylabel('F0 [Hz] (phonating runs: AC > 5 cm³/s)')
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, 'onset_scan_posture.png'), dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--count', type=int, default=100)
    ap.add_argument('--seed', type=int, default=11)
    ap.add_argument('--p-max', type=float, default=1200.0)
    ap.add_argument('--sweep', type=int, nargs='+', metavar='SET',
                    help='instead: these sets from rest over SWEEP_PRESSURES, linear and large strain '
                         '(results/source/onset_scan_sweep.csv)')
    ap.add_argument('--posture', type=int, nargs='+', metavar='SET',
                    help='instead: these sets at --posture-p-sub over POSTURES (elongation), large strain '
                         '(results/source/onset_scan_posture.csv)')
    ap.add_argument('--posture-p-sub', type=float, default=800.0)
    a = ap.parse_args()
    os.makedirs(OUT, exist_ok=True)
    rng = random.Random(a.seed)
    sets = [draw(rng) for _ in range(a.count)]
    if a.sweep:
        return sweep(sets, a.sweep)
    if a.posture:
        return posture(sets, a.posture, a.posture_p_sub)
    # Resumable: a set's row is kept once it has its 240-mode check; every row is
    # written back after each set, so an interrupted scan loses only the sets running.
    by_set = {int(r['set']): r for r in read('onset_scan.csv')}
    todo = [(i, s, a.p_max, by_set.get(i)) for i, s in enumerate(sets)
            if i not in by_set or not finished(by_set[i])]
    with cf.ThreadPoolExecutor(2) as ex:
        for k, row in enumerate(ex.map(onset, todo)):
            by_set[int(row['set'])] = row
            print(f'[{k + 1}/{len(todo)}] set {row["set"]}: onset {row["onset_pa"] or "-"} Pa, '
                  f'{row["frequency_hz"] or "-"} Hz, 240 modes agree: {row["converged"]} {row["note"]}',
                  flush=True)
            write('onset_scan.csv', [by_set[j] for j in sorted(by_set)])
    rows = [by_set[j] for j in sorted(by_set)]
    low = [r for r in rows if str(r['converged']) == '1' and r['onset_pa'] not in ('', None)
           and float(r['onset_pa']) < LOW_ONSET
           and LOW_BAND[0] <= float(r['frequency_hz']) <= LOW_BAND[1]]
    print(f'{len(low)} of {len(rows)} sets have their onset below {LOW_ONSET:.0f} Pa in '
          f'{LOW_BAND[0]:.0f}-{LOW_BAND[1]:.0f} Hz', flush=True)
    cases = []
    for r in low:
        onset_p = float(r['onset_pa'])
        for p in sorted({round(1.1 * onset_p, 1)} | ({800.0} if onset_p < 800 else set())):
            cases += [(int(r['set']), sets[int(r['set'])], p, start, 'linear') for start in ('rest', 'ramp')]
        cases.append((int(r['set']), sets[int(r['set'])], 800.0, 'rest', 'large-strain'))
    timed = read('onset_scan_time.csv')
    have = {(int(t['set']), t['start'], float(t['p_sub']), t.get('law') or 'linear') for t in timed}
    todo = [c for c in cases if (c[0], c[3], round(c[2], 1), c[4]) not in have]
    run_in_time(todo, timed, 'onset_scan_time.csv')
    plot(rows, timed)
    summary(rows, timed)


if __name__ == '__main__':
    main()
