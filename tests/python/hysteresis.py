"""Phonation onset and offset of the default pair: the pressure hysteresis.

Each case runs VocalFold.fmu through FMPy for 0.75 s with p_sub as an input signal:
either held at p from rest (the onset from rest), or held at 800 Pa for 0.25 s (a
limit cycle) and then stepped down to p (the offset: does the cycle survive?).
Measured over the last 0.3 s. The full-order fold, and the Craig–Bampton 160 reduced
fold at the pressures near the onset (issue 9's near-onset comparison). And the
onset from a slow start: p_sub ramped from 0 over 0.1 s to 800 and 820 Pa and held
for 2 s, measured in 0.3 s windows (the static state's linear instability, 149.5 Hz
from 788 Pa, growing and then taken over by the large cycle). About a minute and a
half on two cores; writes results/source/hysteresis.csv, hysteresis.png and
ramp_onset.csv.

    python tests/python/hysteresis.py
"""
import concurrent.futures as cf
import csv
import os
import sys

import fmpy
import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from analysis import source_metrics  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
FMU = os.path.join(ROOT, 'fmus', 'VocalFold.fmu')
OUT = os.path.join(ROOT, 'results', 'source')
STOP, SWITCH, WINDOW, START_P = 0.75, 0.25, 0.3, 800.0
MODELS = {'full': {}, 'cb160': {'reduction': 2, 'n_modes': 160}}
FROM_REST = [300, 400, 500, 600, 700, 725, 800]
FROM_CYCLE = [700, 600, 500, 400, 350, 300]


def run(case):
    model, start, p = case
    p0 = START_P if start == 'cycle' else p
    signal = np.array([(0.0, p0), (SWITCH, p0), (SWITCH + 1e-9, p), (STOP, p)],
                      dtype=[('time', float), ('p_sub', float)])
    r = fmpy.simulate_fmu(FMU, stop_time=STOP, output_interval=1e-4, input=signal,
                          start_values=MODELS[model])
    m = source_metrics(r, STOP - WINDOW)
    return dict(model=model, start=start, p_sub=p, **{k: m[k] for k in (
        'F0_Hz', 'mean_flow_cm3_s', 'ac_flow_cm3_s', 'closed_quotient', 'pulses_per_cycle')})


def ramp(case):
    """The windowed measures of a run whose p_sub rises from 0 to `p` over `t_ramp` s."""
    p, t_ramp, stop = case
    signal = np.array([(0.0, 0.0), (t_ramp, p), (stop, p)], dtype=[('time', float), ('p_sub', float)])
    r = fmpy.simulate_fmu(FMU, stop_time=stop, output_interval=1e-4, input=signal)
    rows = []
    for t1 in np.arange(0.4, stop + 1e-9, 0.4):
        m = source_metrics(r, t1 - WINDOW, t1)
        rows.append(dict(p_sub=p, t_ramp=t_ramp, window_end_s=round(t1, 3), **{k: m[k] for k in (
            'F0_Hz', 'mean_flow_cm3_s', 'ac_flow_cm3_s', 'closed_quotient', 'probe_p2p_mm')}))
    return rows


def write(name, rows):
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, name), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def main():
    cases = [('full', 'rest', p) for p in FROM_REST] + [('full', 'cycle', p) for p in FROM_CYCLE]
    cases += [('cb160', 'rest', 700), ('cb160', 'cycle', 700)]
    rows = []
    with cf.ProcessPoolExecutor(2) as ex:
        for i, row in enumerate(ex.map(run, cases)):
            rows.append(row)
            print(f'[{i + 1}/{len(cases)}] {row["model"]} from {row["start"]} at {row["p_sub"]:.0f} Pa: '
                  f'F0 {row["F0_Hz"]:.1f} Hz, AC {row["ac_flow_cm3_s"]:.1f} cm3/s, '
                  f'mean {row["mean_flow_cm3_s"]:.1f} cm3/s, {row["pulses_per_cycle"]:.2f} pulses', flush=True)
        ramps = [row for rows_of in ex.map(ramp, [(800.0, 0.1, 2.0), (820.0, 0.1, 2.0)]) for row in rows_of]
    for row in ramps:
        print(f'ramp to {row["p_sub"]:.0f} Pa, window ending {row["window_end_s"]:.1f} s: F0 {row["F0_Hz"]:.1f} Hz, '
              f'AC {row["ac_flow_cm3_s"]:.1f} cm3/s, probe {row["probe_p2p_mm"]:.2f} mm', flush=True)
    write('hysteresis.csv', rows)
    write('ramp_onset.csv', ramps)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    for start, mark, label in [('rest', 'o-', 'from rest'), ('cycle', 's--', 'down from 800 Pa')]:
        sel = sorted((r for r in rows if r['model'] == 'full' and r['start'] == start), key=lambda r: r['p_sub'])
        p = [r['p_sub'] for r in sel]
        ax[0].plot(p, [r['ac_flow_cm3_s'] for r in sel], mark, label=label)
        ax[1].plot(p, [r['F0_Hz'] if r['ac_flow_cm3_s'] > 1 else np.nan for r in sel], mark, label=label)
    ax[0].set(xlabel='p_sub [Pa]', ylabel='AC flow [cm³/s]', title='full-order default pair')
    ax[1].set(xlabel='p_sub [Pa]', ylabel='F0 [Hz] (oscillating cases)')
    ax[0].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, 'hysteresis.png'), dpi=120)


if __name__ == '__main__':
    main()
