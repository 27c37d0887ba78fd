"""Couples VocalFold.fmu between Lungs.fmu and VocalTract.fmu through wave ports,
stepping exactly as FMPy's SSP runner does (Jacobi: every FMU steps with the
others' outputs of the previous communication point), so that a scripted run and
`simulate_ssp` on fmus/Voice.ssp give the same flow. Also the uncoupled source
(pressure ports, p_supra = 0) and the pressure-port coupling that diverges.
"""
import os
import shutil
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import fmu_slaves  # noqa: E402
from acoustics_analysis import parabolic_offset  # noqa: E402

FS = 44100.0


class Fmu:
    """One FMU2Slave with variables by name."""

    def __init__(self, name, instance=None):
        self.dir, self.md = fmu_slaves.unpack(name, tempfile.mkdtemp())
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.fmu, self.vr = fmu_slaves.slave((self.dir, self.md), instance_name=instance or name)
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()

    def set(self, **values):
        for k, v in values.items():
            t = self.types[k]
            if t == 'Real':
                self.fmu.setReal([self.vr[k]], [float(v)])
            elif t == 'Integer':
                self.fmu.setInteger([self.vr[k]], [int(v)])
            elif t == 'Boolean':
                self.fmu.setBoolean([self.vr[k]], [bool(v)])
            else:
                self.fmu.setString([self.vr[k]], [str(v)])

    def get(self, *names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass  # after an error only fmi2FreeInstance is allowed
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def ramp(t, p, rise):
    """Lung pressure p rising over `rise` seconds (a raised cosine: no click)."""
    return p if t >= rise else p * 0.5 * (1 - np.cos(np.pi * t / rise))


def couple(vowel='a', p_lung=800.0, duration=1.0, rise=0.02, fold=None, tract=None, progress=None,
           ports='wave', area_file=None, keep_partial=False, lungs=None):
    """Runs the three FMUs at 44.1 kHz. ports='wave' couples them through wave ports
    (the tubes drop one sample of length at the glottis, port_delay = 1); ports='pressure'
    feeds the tract's glottal-end pressure to p_supra one step late (diverges).
    Returns a dict of arrays (time, Q, ..., p_rad); with keep_partial, a run that fails
    returns what it had, with the message under 'error'."""
    vf, vt, lu = Fmu('VocalFold'), Fmu('VocalTract'), Fmu('Lungs')
    try:
        vt.set(**({'area_file': area_file} if area_file else {'vowel': vowel}), **(tract or {}))
        lu.set(**(lungs or {}))
        a_supra, = vt.get('A_glottal_end')
        a_sub, = lu.get('A_glottal_end')
        if ports == 'wave':
            vf.set(wave_ports=True, A_sub=a_sub, A_supra=a_supra)
        vf.set(**(fold or {}))
        lu.set(p_lung=ramp(0.0, p_lung, rise))
        for f in (vf, vt, lu):
            f.fmu.exitInitializationMode()
        h = 1.0 / FS
        n = int(round(duration * FS))
        names = ['Q', 'A_min', 'p_sub_glottis', 'p_supra_glottis', 'right.probe_uy', 'wave_sub_out', 'wave_supra_out']
        rec = {k: np.zeros(n) for k in names + ['p_rad', 'u_lips', 'closed', 'p_lung']}
        rec['time'] = (np.arange(n) + 1) * h
        # The connectors, as the SSP runner keeps them: all 0 before the first step.
        w_sub_out = w_supra_out = w_tract = w_lungs = p_glottal = 0.0
        rec['error'] = None
        for k in range(n):
            t = k * h
            if ports == 'wave':
                vf.set(wave_sub_in=w_lungs, wave_supra_in=w_tract)
            else:
                vf.set(p_sub=ramp(t, p_lung, rise), p_supra=p_glottal)
            vt.set(wave_in=w_supra_out)
            lu.set(wave_in=w_sub_out, p_lung=ramp(t, p_lung, rise))
            try:
                for f in (vf, vt, lu):
                    f.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            except Exception as e:
                if not keep_partial:
                    raise
                rec['error'] = f'{e} at t = {t:.5f} s'
                for key in rec:
                    if isinstance(rec[key], np.ndarray):
                        rec[key] = rec[key][:k]
                break
            out = vf.get(*names)
            w_sub_out, w_supra_out = out[5], out[6]
            w_tract, p_rad, u_lips, p_glottal = vt.get('wave_out', 'p_rad', 'u_lips', 'p_glottal_end')
            w_lungs, = lu.get('wave_out')
            if ports == 'pressure':
                # Pressure ports: the fold's flow drives the tract as a volume velocity.
                w_supra_out = w_tract + vt_z0(a_supra) * out[0]
            for key, v in zip(names, out):
                rec[key][k] = v
            rec['p_rad'][k], rec['u_lips'][k] = p_rad, u_lips
            rec['closed'][k] = vf.fmu.getBoolean([vf.vr['closed']])[0]
            rec['p_lung'][k] = ramp(t, p_lung, rise)
            if progress and k % 2205 == 0:
                progress(t, duration)
        rec['A_sub'], rec['A_supra'] = a_sub, a_supra
        return rec
    finally:
        for f in (vf, vt, lu):
            f.close()


# An irregular coupled cycle is chaotic: one run is one draw, and round-off (a
# reordered sum in a new build) can turn a verdict on it (README, Coupling). Tests on
# such runs judge the runs at p_lung × (1 + k·1e-9) for these k together, as the
# Model Exchange test judges CVODE's (test_model_exchange.py).
PERTURBATIONS = (0, 1, -1)


def couple_perturbed(vowel, p_lung, duration, ks=PERTURBATIONS, workers=2, **options):
    """`couple` at p_lung × (1 + k·1e-9) for each k in `ks`, `workers` runs at a time
    (one process a core); the runs in the order of `ks`."""
    import concurrent.futures as cf
    with cf.ProcessPoolExecutor(workers) as ex:
        runs = [ex.submit(couple, vowel, p_lung * (1 + k * 1e-9), duration, **options) for k in ks]
        return [run.result() for run in runs]


def finished(runs):
    """The runs of `couple_perturbed` (with keep_partial) that got to the end."""
    return [r for r in runs if r['error'] is None]


def vt_z0(area, rho=1.2, c=350.0):
    return rho * c / area


def impulse_samples(name, settings, measured, n):
    """Drives the glottal end of a tube FMU (port_delay 0) with a volume-velocity impulse
    U_g = 1e-6 m³/s for one sample, the glottis otherwise rigid: wave_in = wave_out + Z₀ U_g
    (LeTalker's glottal boundary). Returns `measured` at the n samples, per unit U_g
    [its unit per m³/s]."""
    fmu = Fmu(name, 'impulse')
    try:
        fmu.set(port_delay=0, **settings)
        fmu.fmu.exitInitializationMode()
        a0, = fmu.get('A_glottal_end')
        z0 = vt_z0(a0)
        h = 1.0 / FS
        y = np.zeros(n)
        w_out = 0.0
        for k in range(n):
            fmu.set(wave_in=w_out + z0 * (1e-6 if k == 0 else 0.0))
            fmu.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            w_out, y[k] = fmu.get('wave_out', measured)
        return y / 1e-6
    finally:
        fmu.close()


def impulse_response(name, settings, measured, n):
    """The spectrum of `measured` per unit U_g (`impulse_samples`), after a light
    exponential window (e-folding 0.1 s) that turns the lines of a lossless tube into
    peaks without sidelobes (it adds about 3 Hz of bandwidth, no shift)."""
    y = impulse_samples(name, settings, measured, n) * np.exp(-np.arange(n) / FS / 0.1)
    return np.fft.rfftfreq(8 * n, 1.0 / FS), np.abs(np.fft.rfft(y, 8 * n))


def through_rigid_tract(q, vowel='a', n=4096):
    """The sound p_rad [Pa] that the flow q [m³/s] would radiate through the tract with a
    rigid glottis (the tract's own filter, no source-tract interaction): q convolved
    with the tract's p_rad impulse response."""
    h = impulse_samples('VocalTract', {'vowel': vowel}, 'p_rad', n)
    q = np.asarray(q, float)
    return np.convolve(q - q.mean(), h)[:len(q)]


def tract_response(vowel='a', n=2 ** 15, lossless=False, radiation=True, area_file=None):
    """The tract's volume-velocity transfer |U_lips/U_glottis| (f, |H|)."""
    settings = {'area_file': area_file} if area_file else {'vowel': vowel}
    settings.update(radiation=radiation, **({'wall_loss': 0.0} if lossless else {}))
    return impulse_response('VocalTract', settings, 'u_lips', n)


def peaks(f, mag, count=4, fmin=150.0, span=60.0):
    """The first `count` maxima of |H| above fmin that are the largest within ±span Hz,
    refined by a parabola through the three bins around each."""
    out = []
    w = max(1, int(span / (f[1] - f[0])))
    for i in range(1, len(mag) - 1):
        if f[i] > fmin and mag[i] == np.max(mag[max(0, i - w):i + w + 1]):
            out.append(f[i] + parabolic_offset(*np.log(mag[i - 1:i + 2])) * (f[1] - f[0]))
            if len(out) == count:
                break
    return out


def lungs_impedance(n=2 ** 14):
    """The subglottal input impedance |p/U| seen from the glottis (p_lung = 0)."""
    return impulse_response('Lungs', {'p_lung': 0.0}, 'p_glottal_end', n)
