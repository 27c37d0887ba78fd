"""Issue 10: a polyp on the left fold in time, the 3D fold against the 2D section.

Runs the healthy pair and the pair with a polyp on the left fold (B = C = 1 mm, the
2D section's one that phonates: README, The polyp) at 700-1000 Pa, each as the 2D section
(full order) and as the 3D fold (reduced, 400 modes, the fold-air interface every
0.45 mm so that the polyp's refined z-levels do not multiply the medial points in x),
and compares F0, flows, MFDR and where along the fold the glottis closes:

    .venv/bin/python tests/python/polyp_3d_time.py [--stop 0.25] [--window 0.1] [--pressures P ...]

With --pitch-intensity it is the thesis's pitch-intensity study in 3D: the healthy pair
and the two polyps of `study.py pitch-intensity` (small: B 0.5, C 0.3 mm; large: B 1.0,
C 0.6 mm; A 1.5 mm, its default, in 3D) at 600-1000 Pa, written as pitch_intensity.csv,
pitch_intensity_slices.csv and pitch_intensity.png (each polyp's bases are built once,
about 11 minutes, then cached; --jobs 1 runs one case at a time).

The 3D polyp case is the slow one: its two reduced bases (93,930 DOFs, 0.43 and 0.47 GB)
took 11 minutes to build on this project's 2-core machine with another job running, and
are kept in results/polyp-3d-time/cache for the next run; with them the 0.25 s run takes
about 2.5 minutes (the healthy 3D pair under a minute, the 2D cases seconds): about 8
minutes for the four pressures.
Resumable: a case whose CSVs (or, for a run that left the model's range, its .error
file) are in results/polyp-3d-time/runs is read back, not rerun.
Writes summary.csv, slices.csv and polyp_3d_time.png there.
"""
import argparse
import concurrent.futures as cf
import csv
import os
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from analysis import source_metrics  # noqa: E402
from study_designs import PAIRINGS  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
# VOCALFOLD_EXE: another build (a copy, so that a long run survives a rebuild).
EXE = os.environ.get('VOCALFOLD_EXE', os.path.join(ROOT, 'target', 'release', 'vocalfold'))
OUT = os.path.join(ROOT, 'results', 'polyp-3d-time')

# The polyps on the left fold, by name (the healthy pair is 'healthy'): this script's
# own B = C = 1 mm, and the two sizes of study.py's pitch-intensity.
POLYPS = {
    'left polyp': {'left.polyp': 'true', 'left.polyp.B': 0.001, 'left.polyp.C': 0.001},
    **{name: settings for name, settings in PAIRINGS.items() if name != 'healthy'},
}
# The tag of each fold's runs in runs/ ('polyp' for the first, as before).
TAGS = {'healthy': 'healthy', 'left polyp': 'polyp', 'small polyp': 'small-polyp',
        'large polyp': 'large-polyp'}
MODELS = {
    '2D': {},
    '3D reduced': {'model_dim': 3, 'reduction': 1, 'n_modes': 400, 'interface_size': 0.00045},
}


def run(tag, settings, stop, p_sub):
    """The CLI run of one case (or the one already in runs/): (outputs, slices), or the
    model's error message (a run that leaves the model's range)."""
    runs = os.path.join(OUT, 'runs')
    os.makedirs(runs, exist_ok=True)
    out, sl = os.path.join(runs, f'{tag}.csv'), os.path.join(runs, f'{tag}_slices.csv')
    failed = os.path.join(runs, f'{tag}.error')
    if os.path.exists(failed):
        with open(failed) as f:
            return f.read()
    if not (os.path.exists(out) and os.path.exists(sl)):
        args = [EXE, 'simulate', '--quiet', '--stop-time', str(stop), '--p-sub', str(p_sub),
                '--out', out + '.part', '--slices-out', sl + '.part']
        if settings.get('model_dim') == 3:
            args += ['--set', f"cache_dir={os.path.join(OUT, 'cache')}"]
        for k, v in settings.items():
            args += ['--set', f'{k}={v}']
        t0 = time.time()
        print(f'{tag}: running {stop} s ...', flush=True)
        r = subprocess.run(args, capture_output=True, text=True)
        if r.returncode != 0:
            message = r.stderr.strip().splitlines()[-1] if r.stderr.strip() else 'failed'
            print(f'{tag}: {message}', flush=True)
            for part in (out + '.part', sl + '.part'):
                if os.path.exists(part):
                    os.remove(part)
            with open(failed, 'w') as f:
                f.write(message)
            return message
        os.replace(out + '.part', out)
        os.replace(sl + '.part', sl)
        print(f'{tag}: {time.time() - t0:.0f} s', flush=True)
    d = np.genfromtxt(out, delimiter=',', names=True, deletechars='')
    e = np.genfromtxt(sl, delimiter=',', names=True, deletechars='')
    return d, e


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--stop', type=float, default=0.25, help='simulated time of each case [s]')
    ap.add_argument('--window', type=float, default=0.1, help='measured over the last WINDOW seconds')
    ap.add_argument('--pressures', type=float, nargs='+', help='subglottal pressures [Pa] '
                    '(default 700-1000, with --pitch-intensity 600-1000 Pa)')
    ap.add_argument('--pitch-intensity', action='store_true',
                    help="the healthy pair and study.py pitch-intensity's two polyp sizes")
    ap.add_argument('--jobs', type=int, default=2, help='cases run at a time')
    a = ap.parse_args()
    folds = ['healthy'] + (['small polyp', 'large polyp'] if a.pitch_intensity else ['left polyp'])
    # The CSVs of the table and of the closure along the fold.
    names = ('pitch_intensity', 'pitch_intensity_slices') if a.pitch_intensity else ('summary', 'slices')
    if a.pressures is None:
        a.pressures = [600.0, 700.0, 800.0, 900.0, 1000.0] if a.pitch_intensity else [700.0, 800.0, 900.0, 1000.0]
    rows, slices, traces = [], [], {}
    # The pressure whose waveforms and closure are plotted.
    shown = 800.0 if 800.0 in a.pressures else a.pressures[len(a.pressures) // 2]
    cases = [(model, fold, p) for model in MODELS for fold in folds for p in a.pressures]

    def case(c):
        model, fold, p = c
        tag = f"{model.split()[0]}_{TAGS[fold]}_{a.stop:g}s_{p:g}Pa"
        return run(tag, {**MODELS[model], **POLYPS.get(fold, {})}, a.stop, p)

    # The first 3D case of each pair builds its reduced bases (and caches them): those
    # run first, side by side, then every other case, `--jobs` at a time.
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        first = [next(c for c in cases if c[0] != '2D' and c[1] == fold) for fold in folds]
        done = dict(zip(first, ex.map(case, first)))
        rest = [c for c in cases if c not in done]
        done.update(zip(rest, ex.map(case, rest)))
    for model, fold, p_sub in cases:
        result = done[(model, fold, p_sub)]
        if isinstance(result, str):
            rows.append({'model': model, 'fold': fold, 'p_sub_Pa': p_sub, 'error': result})
            continue
        d, e = result
        t0 = a.stop - a.window
        m = source_metrics(d, t0)
        late = d['time'] >= t0
        n = int(e['slice'].max()) + 1
        closed = e['closed'].reshape(-1, n)[late]
        rows.append({'model': model, 'fold': fold, 'p_sub_Pa': p_sub,
                     **{k: m[k] for k in ('F0_Hz', 'mean_flow_cm3_s', 'ac_flow_cm3_s', 'closed_quotient',
                                          'open_quotient', 'mfdr_L_s2', 'pulses_per_cycle', 'jitter',
                                          'probe_p2p_mm')},
                     'closed_fraction_mean': float(np.mean(d['closed_fraction'][late]))})
        for j in range(n):
            slices.append({'model': model, 'fold': fold, 'p_sub_Pa': p_sub, 'slice': j,
                           'z_m': float(e['z'][j]), 'closed_fraction': float(closed[:, j].mean())})
        if p_sub == shown:
            traces[(model, fold)] = (d['time'][late], d['Q'][late] * 1e6)
        print(model, fold, ' '.join(f'{k}={v:.4g}' for k, v in rows[-1].items() if isinstance(v, float)),
              flush=True)
    for name, table in zip(names, (rows, slices)):
        keys = list(dict.fromkeys(k for r in table for k in r))
        with open(os.path.join(OUT, f'{name}.csv'), 'w', newline='') as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(table)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(15, 3.6))
    for (model, fold), (t, q) in traces.items():
        ax[0].plot(t, q, label=f'{model}, {fold}', lw=0.9)
    ax[0].set_xlabel('t [s]')
    ax[0].set_ylabel(f'Q [cm³/s] at {shown:g} Pa')
    ax[0].legend(fontsize=7)
    for model in MODELS:
        for fold in folds:
            s = [r for r in slices if r['model'] == model and r['fold'] == fold and r['p_sub_Pa'] == shown]
            ax[1].plot([r['z_m'] * 1e3 for r in s], [r['closed_fraction'] for r in s], 'o-', ms=3,
                       label=f'{model}, {fold}')
    ax[1].set_xlabel('z [mm]')
    ax[1].set_ylabel(f'closed fraction of the time at {shown:g} Pa')
    ax[1].legend(fontsize=7)
    for model in MODELS:
        for fold in folds:
            # A run whose flow swings by less than 10 cm³/s rests (its "F0" is a ripple's).
            r = [x for x in rows if x['model'] == model and x['fold'] == fold and 'F0_Hz' in x
                 and x['ac_flow_cm3_s'] >= 10.0]
            ax[2].plot([x['p_sub_Pa'] for x in r], [x['F0_Hz'] for x in r], 'o-', label=f'{model}, {fold}')
    ax[2].set_xlabel('p_sub [Pa]')
    ax[2].set_ylabel('F0 [Hz]')
    ax[2].legend(fontsize=7)
    fig.tight_layout()
    picture = 'pitch_intensity.png' if a.pitch_intensity else 'polyp_3d_time.png'
    fig.savefig(os.path.join(OUT, picture), dpi=110)
    print(f'wrote {OUT}/{names[0]}.csv, {names[1]}.csv, {picture}')


if __name__ == '__main__':
    main()
