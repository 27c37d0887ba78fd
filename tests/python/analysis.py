"""Signal measures used by the tests, the demo and the studies, independent of the model code.

Voice-source measures follow their usual definitions (e.g. Titze 1994, "Principles of
voice production"; Holmberg, Hillman & Perkell 1988 for AC flow and MFDR):
- F0 from upward mean crossings of a displacement, interpolated linearly;
- per cycle: AC flow (peak − trough), MFDR (largest negative dQ/dt), open quotient
  (fraction of the cycle with Q above 5 % of the cycle's AC flow over its trough),
  number of flow pulses (maxima above 20 % of the cycle's range);
- closed quotient as the fraction of time the FMU's `closed` output is true;
- jitter as the mean absolute difference of consecutive periods over the mean period.
"""
import numpy as np


def window(result, t0, t1=None):
    t = result['time']
    t1 = t[-1] if t1 is None else t1
    return result[(t >= t0) & (t <= t1)]


def crossings(t, x):
    """Times of the upward crossings of the mean of x, linearly interpolated."""
    x = np.asarray(x) - np.mean(x)
    k = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    return t[k] - x[k] * (t[k + 1] - t[k]) / (x[k + 1] - x[k]), k


def fundamental_frequency(t, x):
    """F0 [Hz] from upward crossings of the mean, with linear interpolation."""
    tc, _ = crossings(t, x)
    if len(tc) < 3:
        return 0.0
    return (len(tc) - 1) / (tc[-1] - tc[0])


def peak_to_peak(x):
    return float(np.max(x) - np.min(x))


def source_metrics(result, t0, t1=None, probe='right.probe_uy'):
    """The voice-source measures of a run over [t0, t1]: a dict in SI-derived units
    (F0 Hz, flows cm³/s, MFDR L/s², probe mm)."""
    w = window(result, t0, t1)
    t, q = w['time'], w['Q'] * 1e6
    tc, k = crossings(t, w[probe])
    out = {
        'F0_Hz': 0.0, 'mean_flow_cm3_s': float(np.mean(q)), 'ac_flow_cm3_s': peak_to_peak(q),
        'closed_quotient': float(np.mean(w['closed'])), 'open_quotient': 1.0, 'mfdr_L_s2': 0.0,
        'pulses_per_cycle': 0.0, 'jitter': 0.0, 'probe_p2p_mm': peak_to_peak(w[probe]) * 1e3,
        'peak_flow_cm3_s': float(np.max(q)), 'cycles': max(len(tc) - 1, 0),
    }
    if 'closed_fraction' in w.dtype.names:
        # The closed share of the glottis length: how far along the fold it closes.
        out['closed_fraction_mean'] = float(np.mean(w['closed_fraction']))
        out['closed_fraction_max'] = float(np.max(w['closed_fraction']))
    if len(tc) < 3:
        return out
    periods = np.diff(tc)
    dq = np.gradient(w['Q'], t) * 1e3  # L/s²
    ac, mfdr, oq, pulses = [], [], [], []
    for a, b in zip(k[:-1], k[1:]):
        qq = q[a:b + 1]
        rng = qq.max() - qq.min()
        ac.append(rng)
        mfdr.append(-np.min(dq[a:b + 1]))
        oq.append(np.mean(qq > qq.min() + 0.05 * rng))
        peaks = (qq[1:-1] > qq[:-2]) & (qq[1:-1] >= qq[2:]) & (qq[1:-1] > qq.min() + 0.2 * rng)
        pulses.append(int(np.sum(peaks)))
    out.update({
        'F0_Hz': float(1.0 / np.mean(periods)),
        'ac_flow_cm3_s': float(np.mean(ac)),
        'open_quotient': float(np.mean(oq)),
        'mfdr_L_s2': float(np.mean(mfdr)),
        'pulses_per_cycle': float(np.mean(pulses)),
        'jitter': float(np.mean(np.abs(np.diff(periods))) / np.mean(periods)) if len(periods) > 1 else 0.0,
    })
    return out
