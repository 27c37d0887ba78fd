"""The model speaks: VocalFold.fmu between Lungs.fmu and VocalTract.fmu, coupled through
wave ports at 44.1 kHz (the same Jacobi stepping as FMPy's simulate_ssp on fmus/Voice.ssp).

Writes results/<vowel>.wav (the radiated sound), results/<vowel>.csv (flow, pressures,
sound), results/<vowel>.png (the flow pulse, the sound, and its spectrum with the tract's
own formants marked) and results/<vowel>.json (measures, with an uncoupled run of the same
fold for the source-tract interaction).

    python tests/python/speak.py [--vowel a] [--p-lung 600] [--duration 1.0] [--set NAME=VALUE ...]

`--set` sets a VocalFold.fmu parameter (repeatable), e.g. `--set large_deformation=true`.
"""
import argparse
import json
import os
import sys
import wave

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import voice  # noqa: E402
from analysis import source_metrics  # noqa: E402
from acoustics_analysis import f0_autocorrelation, lpc_formants, pulse_shape  # noqa: E402
from settings_arg import name_value  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


def progress(t, total):
    print(f'\r  t = {t:.3f} s ({100 * t / total:5.1f} %)', end='', flush=True)


def write_wav(path, x, fs=44100):
    x = x - np.mean(x) if len(x) else x
    peak = np.max(np.abs(x)) if len(x) else 0.0
    pcm = np.int16(np.clip(x / (peak or 1.0), -1, 1) * 30000)
    with wave.open(path, 'wb') as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(fs)
        w.writeframes(pcm.tobytes())


def parse_setting(text):
    """'name=value' -> (name, bool | int | float | str), as FMPy's start values."""
    name, value = name_value(text)
    low = value.strip().lower()
    if low in ('true', 'false'):
        return name, low == 'true'
    for kind in (int, float):
        try:
            return name, kind(value)
        except ValueError:
            pass
    return name, value


def write_run(r, out, vowel, skip=0.05):
    """The radiated sound as WAV (after the first `skip` seconds, the lung-pressure
    ramp) and the run as CSV."""
    write_wav(os.path.join(out, f'{vowel}.wav'), r['p_rad'][r['time'] > skip])
    cols = ['time', 'p_lung', 'Q', 'A_min', 'p_sub_glottis', 'p_supra_glottis', 'p_rad', 'u_lips', 'closed']
    np.savetxt(os.path.join(out, f'{vowel}.csv'), np.column_stack([r[c] for c in cols]), delimiter=',',
               header=','.join(cols), comments='')


def speak(vowel, p_lung, duration, out, fold=None):
    fold = dict(fold or {})
    os.makedirs(out, exist_ok=True)
    print(f'/{vowel}/ at p_lung = {p_lung} Pa for {duration} s (three FMUs, wave ports, 44.1 kHz)'
          + (f', VocalFold {fold}' if fold else ''))
    r = voice.couple(vowel, p_lung, duration, fold=fold, progress=progress, keep_partial=True)
    print()
    if r['error'] is not None:
        # The model stopped (its own message is above, from the FMU's logger): keep
        # what it ran, say where it stopped, and leave the measures out.
        stopped = float(r['time'][-1]) if len(r['time']) else 0.0
        summary = {'vowel': vowel, 'p_lung_Pa': p_lung, 'duration_s': duration,
                   'vocalfold_settings': fold, 'error': r['error'], 'stopped_at_s': stopped}
        with open(os.path.join(out, f'{vowel}.json'), 'w') as fh:
            json.dump(summary, fh, indent=2, default=float)
        write_run(r, out, vowel, skip=0.0)
        print(f'the coupled run stopped at t = {stopped:.4f} s of {duration} s: {r["error"]}\n'
              f'wrote what it ran to {out}/{vowel}.wav, .csv and the error to {vowel}.json')
        return summary
    late = r['time'] >= duration / 2
    f, h = voice.tract_response(vowel)
    tract_formants = voice.peaks(f, h, 4)
    sound = r['p_rad'][late]
    f0_sound = f0_autocorrelation(sound)
    f0_flow = f0_autocorrelation(r['Q'][late])
    formants = lpc_formants(sound)
    # What LPC reads from this flow through the tract's own filter (rigid glottis): the
    # estimator's own bias for this source, apart from any source-tract interaction.
    formants_rigid = lpc_formants(voice.through_rigid_tract(r['Q'], vowel)[late])
    # The same fold without the tubes: pressure ports, p_sub = p_lung, p_supra = 0.
    import fmpy
    base = fmpy.simulate_fmu(os.path.join(ROOT, 'fmus', 'VocalFold.fmu'), stop_time=duration / 2,
                             output_interval=1 / 44100, start_values={'p_sub': p_lung, **fold})
    coupled_rec = np.array(list(zip(r['time'], r['Q'], r['right.probe_uy'], r['closed'])),
                           dtype=[('time', float), ('Q', float), ('right.probe_uy', float), ('closed', float)])
    summary = {
        'vowel': vowel, 'p_lung_Pa': p_lung, 'duration_s': duration, 'vocalfold_settings': fold,
        'A_sub_m2': r['A_sub'], 'A_supra_m2': r['A_supra'],
        'F0_sound_Hz': f0_sound, 'F0_flow_Hz': f0_flow,
        'formants_sound_Hz': formants[:3], 'formants_tract_Hz': tract_formants[:3],
        'formants_flow_through_rigid_tract_Hz': formants_rigid[:3],
        'coupled': {**source_metrics(coupled_rec, duration / 2), **pulse_shape(r['Q'][late])},
        'uncoupled': {**source_metrics(base, duration / 4),
                      **pulse_shape(base['Q'][base['time'] >= duration / 4])},
    }
    with open(os.path.join(out, f'{vowel}.json'), 'w') as fh:
        json.dump(summary, fh, indent=2, default=float)
    write_run(r, out, vowel)

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(3, 1, figsize=(8, 8))
    w = r['time'] >= duration - 0.03
    t_ms = r['time'][w] * 1e3
    ax[0].plot(t_ms, r['Q'][w] * 1e6, label='coupled')
    bw = base['time'] >= base['time'][-1] - 0.03
    ax[0].plot(base['time'][bw] * 1e3 - base['time'][bw][0] * 1e3 + t_ms[0], base['Q'][bw] * 1e6, '--',
               alpha=0.6, label='uncoupled (p_supra = 0)')
    ax[0].set_ylabel('glottal flow Q [cm³/s]')
    ax[0].legend(loc='upper right')
    ax[1].plot(t_ms, r['p_rad'][w])
    ax[1].set_ylabel(f'sound p_rad [Pa] at 0.3 m')
    ax[1].set_xlabel('time [ms]')
    spec = np.abs(np.fft.rfft(sound * np.hanning(len(sound))))
    fs = np.fft.rfftfreq(len(sound), 1 / 44100)
    ax[2].semilogy(fs, spec / spec.max(), lw=0.7)
    for fk in tract_formants[:3]:
        ax[2].axvline(fk, color='r', ls='--', lw=0.8)
    ax[2].set_xlim(0, 5000)
    ax[2].set_xlabel('frequency [Hz]  (red: the tract\'s own formants)')
    ax[2].set_ylabel('|P_rad| (normalized)')
    fig.suptitle(f'/{vowel}/ at p_lung {p_lung:.0f} Pa: F0 {f0_sound:.0f} Hz, '
                 f'formants {", ".join(f"{x:.0f}" for x in formants[:3])} Hz '
                 f'(tract: {", ".join(f"{x:.0f}" for x in tract_formants[:3])})')
    fig.tight_layout()
    fig.savefig(os.path.join(out, f'{vowel}.png'), dpi=110)
    print(json.dumps(summary, indent=2, default=float))
    print(f'wrote {out}/{vowel}.wav, .csv, .png, .json')
    return summary


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--vowel', default='a', help='a, i, u, ae, ih, eh, ah, ao, o, uh, er')
    ap.add_argument('--p-lung', type=float, default=600.0, help='lung pressure [Pa]')
    ap.add_argument('--duration', type=float, default=1.0, help='simulated time [s]')
    ap.add_argument('--out', default=os.path.join(ROOT, 'results'))
    ap.add_argument('--set', dest='settings', action='append', type=parse_setting, default=[],
                    metavar='NAME=VALUE', help='a VocalFold.fmu parameter, e.g. large_deformation=true (repeatable)')
    a = ap.parse_args()
    if not a.duration >= 0.1:
        ap.error(f'--duration {a.duration}: at least 0.1 s (the sound leaves out the first 0.05 s, '
                 'the lung-pressure ramp, and the measures need cycles after it)')
    summary = speak(a.vowel, a.p_lung, a.duration, a.out, fold=dict(a.settings))
    sys.exit(1 if 'error' in summary else 0)


if __name__ == '__main__':
    main()
