"""Signal measures used by the tests and the demo, independent of the model code."""
import numpy as np


def window(result, t0, t1=None):
    t = result['time']
    t1 = t[-1] if t1 is None else t1
    return result[(t >= t0) & (t <= t1)]


def fundamental_frequency(t, x):
    """F0 [Hz] from upward crossings of the mean, with linear interpolation."""
    x = np.asarray(x) - np.mean(x)
    k = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    if len(k) < 3:
        return 0.0
    tc = t[k] - x[k] * (t[k + 1] - t[k]) / (x[k + 1] - x[k])
    return (len(tc) - 1) / (tc[-1] - tc[0])


def peak_to_peak(x):
    return float(np.max(x) - np.min(x))
