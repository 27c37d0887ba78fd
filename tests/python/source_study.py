"""The voice-source study of issue 6: calibration sensitivities, posture (F0 against
elongation), pressure sweep, asymmetry sweep, mesh and time-step convergence with the
run-to-run noise floor. Runs `vocalfold simulate` (the FMU's own model code, bit for bit
the FMU's output) two cases at a time and writes results/source/ (CSV per sweep, PNG
plots, summary JSON). Usage:

    python tests/python/source_study.py [all|sensitivity|posture|pressure|asymmetry|convergence|
                                         large-deformation|large-deformation-search|
                                         longitudinal-3d|fibre-modulus-3d|poisson|
                                         large-deformation-posture|low-mode-damping|
                                         contact-stiffness|slices|slice-closure|air-and-collision|
                                         face-pressures|cover-shear-3d|
                                         cover-shear-search|published-cover-onset|
                                         large-strain-published-cover|similarity]

Each case runs `--stop-time` seconds (default 0.5) and is measured over its last 0.3 s.

`--base NAME=VALUE` (repeatable) sets a parameter in every case (a case's own
settings win), so the study surveys a candidate default without editing
modelDescription.xml; `--out-dir` writes it elsewhere than results/source, e.g.

    python tests/python/source_study.py all --base cover.E_p=2041 --base cover.G_z=10000 \
        --base rest_gap=0 --base face_pressures=true --out-dir results/source_set_b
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
import time

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from analysis import source_metrics  # noqa: E402
from settings_arg import name_value  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
# VOCALFOLD_EXE: another build (a copy, so that long studies survive a rebuild).
EXE = os.environ.get('VOCALFOLD_EXE', os.path.join(ROOT, 'target', 'release', 'vocalfold'))
OUT = os.path.join(ROOT, 'results', 'source')
# Parameters set in every case (--base): a candidate default surveyed as the default is.
BASE = {}


def log_uniform(rng, a, b):
    """A draw of `rng` log-uniform on [a, b] (the random searches' moduli)."""
    return math.exp(rng.uniform(math.log(a), math.log(b)))

# One sweep per calibrated default: parameter and its values (the default among them).
SENSITIVITY = {
    'elongation': [-0.15, -0.1, -0.04, 0.05, 0.1],
    'rest_gap': [-2e-4, -1.2e-4, -5e-5, 0.0, 1e-4],
    'cover.E_p': [550, 825, 1100, 1650, 2200],
    'ligament.E_p': [850, 1275, 1700, 2550, 3400],
    'body.E_p': [2500, 3750, 5000, 7500, 10000],
    'cover.G_z': [1500, 2250, 3000, 4500, 6000],
    'ligament.G_z': [4000, 6000, 8000, 12000, 16000],
    'body.G_z': [5750, 8625, 11500, 17250, 23000],
    'rayleigh_beta': [2e-5, 2.5e-5, 3e-5, 4e-5, 5e-5],
    'rayleigh_alpha': [0.0, 10.0, 28.0, 60.0, 120.0],
    'fold_length': [0.010, 0.012, 0.014, 0.016, 0.018],
    'body.activation': [0.0, 0.01, 0.05, 0.1, 0.2],
    # The flow's two empirical constants over their reported ranges (flow.rs).
    'alpha_vc': [1.0, 1.1, 1.2, 1.35, 1.5],
    'gamma_sep': [1.1, 1.15, 1.2, 1.35, 1.47, 1.5],
}
POSTURE = [-0.3, -0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3]
PRESSURES = [100, 200, 300, 400, 500, 600, 800, 1000, 1200, 1400, 1600, 1800, 2000]
FACTORS = [0.5, 0.7, 0.85, 1.0, 1.25, 1.5, 2.0]


def simulate(settings, p_sub=800.0, stop=0.5, window=0.3, tag='case', out_dir=None):
    """Runs the CLI, returns the source metrics of the last `window` seconds (or the error)."""
    settings = {**BASE, **settings}
    path = os.path.join(out_dir or OUT, 'runs', tag + '.csv')
    os.makedirs(os.path.dirname(path), exist_ok=True)
    args = [EXE, 'simulate', '--quiet', '--stop-time', str(stop), '--p-sub', str(p_sub), '--out', path]
    for k, v in settings.items():
        args += ['--set', f'{k}={v}']
    t0 = time.time()
    r = subprocess.run(args, capture_output=True, text=True)
    wall = time.time() - t0
    if r.returncode != 0:
        return {'error': r.stderr.strip().splitlines()[-1] if r.stderr else 'failed', 'wall_s': wall}
    d = np.genfromtxt(path, delimiter=',', names=True, deletechars='')
    os.remove(path)
    m = source_metrics(d, stop - window)
    m['wall_s'] = wall
    m['contact_force_max_N'] = float(np.max(d['contact_force']))
    return m


def run_cases(cases, name, stop=0.5, window=0.3):
    """cases: list of (label dict, settings dict, p_sub), each run `stop` seconds and
    measured over its last `window`. Writes results/source/<name>.csv."""
    rows = []
    with cf.ThreadPoolExecutor(2) as ex:
        futs = [ex.submit(simulate, s, p, stop, window, f'{name}_{i}') for i, (_, s, p) in enumerate(cases)]
        for i, ((label, _, p), f) in enumerate(zip(cases, futs)):
            m = f.result()
            row = dict(label, p_sub=p, **m)
            rows.append(row)
            print(f'  [{i + 1}/{len(cases)}] {name}', ' '.join(f'{k}={v}' for k, v in label.items()),
                  f"F0={m.get('F0_Hz', float('nan')):.1f}" if 'F0_Hz' in m else m.get('error', ''), flush=True)
    write_rows(rows, name)
    return rows


def write_rows(rows, name):
    """results/source/<name>.csv: every key of any row a column (the first row's first)."""
    keys = sorted({k for r in rows for k in r}, key=lambda k: (k not in rows[0], k))
    with open(os.path.join(OUT, f'{name}.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)


def plot_sweep(rows, x, name, xlabel, logx=False, metrics=('F0_Hz', 'closed_quotient', 'mean_flow_cm3_s')):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, len(metrics), figsize=(4 * len(metrics), 3.2))
    for a, m in zip(ax, metrics):
        xs = [r[x] for r in rows if m in r]
        ys = [r[m] for r in rows if m in r]
        a.plot(xs, ys, 'o-')
        bad = [r[x] for r in rows if 'error' in r]
        for b in bad:
            a.axvline(b, color='r', alpha=0.3)
        a.set_xlabel(xlabel)
        a.set_ylabel(m)
        if logx:
            a.set_xscale('log')
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, f'{name}.png'), dpi=100)
    plt.close(fig)


def sensitivity():
    out = {}
    for par, values in SENSITIVITY.items():
        rows = run_cases([({par: v}, {par: v}, 800.0) for v in values], 'sensitivity_' + par.replace('.', '_'))
        plot_sweep(rows, par, 'sensitivity_' + par.replace('.', '_'), par)
        out[par] = rows
    return out


def posture():
    rows = run_cases([({'elongation': e}, {'elongation': e}, 800.0) for e in POSTURE], 'posture')
    plot_sweep(rows, 'elongation', 'posture', 'elongation (strain)')
    return rows


def pressure():
    rows = run_cases([({}, {}, p) for p in PRESSURES], 'pressure')
    plot_sweep(rows, 'p_sub', 'pressure', 'P_sub [Pa]')
    return rows


def asymmetry():
    cases = [({'side': s, 'factor': f}, {f'{s}.stiffness_factor': f}, 800.0) for s in ('left', 'right') for f in FACTORS]
    return run_cases(cases, 'asymmetry')


def convergence():
    """Default mesh against half the element size, dt against dt/2, and the noise floor
    (p_sub changed by 1e-9 relative) of each."""
    from_default = [
        ({'case': 'default'}, {}, 800.0),
        ({'case': 'noise'}, {}, 800.0 * (1 + 1e-9)),
        ({'case': 'mesh/2'}, {'mesh_size': 1.5e-4}, 800.0),
        ({'case': 'dt/2'}, {'dt': 1 / 88200}, 800.0),
    ]
    return run_cases(from_default, 'convergence')


LARGE_DEFORMATION_LAWS = [('linear', {}), ('b=0', {'large_deformation': 'true', 'strain_stiffening': 0}),
                          ('b=3', {'large_deformation': 'true', 'strain_stiffening': 3}),
                          ('b=8', {'large_deformation': 'true', 'strain_stiffening': 8})]
LARGE_DEFORMATION_PRESSURES = [500, 800, 1000, 1200, 1400, 1700, 2000]


def large_deformation():
    """The linear section against the coronal-plane large-strain law (README, Large
    deformation): a pressure sweep for each stiffening b and the asymmetric pairs
    (stiffness factor 0.5, 0.7 on the right fold) that blow up the linear fold."""
    cases = [({'law': law, 'right.stiffness_factor': 1.0}, s, float(p))
             for law, s in LARGE_DEFORMATION_LAWS for p in LARGE_DEFORMATION_PRESSURES]
    cases += [({'law': law, 'right.stiffness_factor': f}, dict(s, **{'right.stiffness_factor': f}), 800.0)
              for law, s in LARGE_DEFORMATION_LAWS for f in (0.5, 0.7)]
    rows = run_cases(cases, 'large_deformation')
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    metrics = ('F0_Hz', 'closed_quotient', 'mean_flow_cm3_s', 'ac_flow_cm3_s')
    fig, ax = plt.subplots(1, len(metrics), figsize=(4 * len(metrics), 3.4))
    for law, _ in LARGE_DEFORMATION_LAWS:
        mine = [r for r in rows if r['law'] == law and r['right.stiffness_factor'] == 1.0]
        for a, m in zip(ax, metrics):
            ok = [r for r in mine if m in r]
            a.plot([r['p_sub'] for r in ok], [r[m] for r in ok], 'o-', label=law)
            a.set_xlabel('P_sub [Pa]')
            a.set_ylabel(m)
    ax[0].legend(title='missing point: blew up')
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, 'large_deformation.png'), dpi=100)
    plt.close(fig)
    return rows


def large_deformation_search(count=60, seed=7):
    """A random search of the published ranges with the large-strain fold (b = 0) at
    800 Pa: `count` sets, log-uniform moduli, 0.4 s runs measured over their last 0.2 s
    (README, Large deformation)."""
    rng = random.Random(seed)
    cases = []
    for i in range(count):
        s = {'large_deformation': 'true', 'strain_stiffening': 0,
             'cover.E_p': round(log_uniform(rng, 300, 3000)), 'ligament.E_p': round(log_uniform(rng, 500, 4000)),
             'body.E_p': round(log_uniform(rng, 800, 8000)), 'cover.G_z': round(log_uniform(rng, 1000, 20000)),
             'ligament.G_z': round(log_uniform(rng, 2000, 40000)), 'body.G_z': round(log_uniform(rng, 3000, 40000)),
             'elongation': round(rng.uniform(-0.3, 0.1), 3), 'rest_gap': round(rng.uniform(-2e-4, 5e-5), 6),
             'rayleigh_beta': round(log_uniform(rng, 2e-5, 6e-5), 7)}
        cases.append((dict(s, case=i), s, 800.0))
    return run_cases(cases, 'large_deformation_search', stop=0.4, window=0.2)


THREE_D = {'model_dim': 3, 'mesh_size': 4.5e-4, 'z_size': 1e-3}
# The default longitudinal Young moduli E_z [Pa] of cover, ligament and body (PARAMETERS.md).
E_Z = {'cover.E_z': 20000.0, 'ligament.E_z': 66000.0, 'body.E_z': 80000.0}


def longitudinal_3d():
    """The 3D fold in time (model_dim = 3, the modal study's mesh) with the
    longitudinal Young moduli E_z of all three layers scaled, against the 2D section
    (README, Calibration): 0.4 s runs measured over the last 0.2 s, about 30 minutes
    on two cores (a full-order 3D run takes 5-6 min)."""
    def scaled(f):
        return {k: v * f for k, v in E_Z.items()}
    cases = [({'model': '3D', 'E_z_scale': f}, dict(THREE_D, **scaled(f)), 800.0)
             for f in (1.0, 0.5, 0.35, 0.25)]
    cases += [({'model': '3D, p_sub × (1 + 1e-9)', 'E_z_scale': 0.25}, dict(THREE_D, **scaled(0.25)),
               800.0 * (1 + 1e-9))]
    cases += [({'model': '3D', 'E_z_scale': 0.25}, dict(THREE_D, **scaled(0.25)), p) for p in (600.0, 1000.0)]
    cases += [({'model': '3D, elongation 0.1', 'E_z_scale': 0.25},
               dict(THREE_D, elongation=0.1, **scaled(0.25)), 800.0)]
    cases += [({'model': '2D section', 'E_z_scale': f}, scaled(f), 800.0) for f in (1.0, 0.25)]
    return run_cases(cases, 'longitudinal_3d', stop=0.4, window=0.2)


# The layers' fibre laws (Titze & Story 2002, Table I, eq. 6; src/material/fibre_law.rs):
# the ligament law for cover and ligament, the TA muscle's for the body, and the
# body's active stress (eq. 8, σ_m 105 kPa, ε_m 0.4, b 1.07) at the default activation.
LIGAMENT_LAW = {'sigma_0': 400.0, 'sigma_2': 1393.0, 'eps_1': -0.5, 'eps_2': 0.0, 'b': 17.0}
BODY_LAW = {'sigma_0': 1000.0, 'sigma_2': 1500.0, 'eps_1': -0.5, 'eps_2': -0.05, 'b': 6.5}
E_P = {'cover': 1100.0, 'ligament': 1700.0, 'body': 5000.0}


def fibre_tangent(law, eps):
    """dσ/dε of a passive fibre law at the strain eps [Pa]."""
    t = -law['sigma_0'] / law['eps_1'] if eps >= law['eps_1'] else 0.0
    if eps > law['eps_2']:
        t += law['sigma_2'] * law['b'] * (math.exp(law['b'] * (eps - law['eps_2'])) - 1.0)
    return t


def active_tangent(activation, eps):
    d = eps - 0.4
    return -2.0 * activation * 105e3 * 1.07 * d if 1.0 - 1.07 * d * d > 0.0 else 0.0


def fibre_moduli(eps, activation=0.01):
    """E_z of each layer as the matrix's E_p plus the tangent of its fibre law at the
    posture strain eps: the incremental longitudinal modulus of a fibre-reinforced
    layer, instead of the fixed E_z ≈ 20 E_p."""
    return {'cover.E_z': E_P['cover'] + fibre_tangent(LIGAMENT_LAW, eps),
            'ligament.E_z': E_P['ligament'] + fibre_tangent(LIGAMENT_LAW, eps),
            'body.E_z': E_P['body'] + fibre_tangent(BODY_LAW, eps) + active_tangent(activation, eps)}


def fibre_modulus_3d():
    """The 3D fold (as longitudinal-3d) with E_z following the fibre laws' tangent over
    the posture: 800 Pa, elongation −0.04 (default) … 0.2; about 20 minutes."""
    cases = [({'model': '3D', 'elongation': e, **fibre_moduli(e)}, dict(THREE_D, elongation=e, **fibre_moduli(e)), 800.0)
             for e in (-0.04, 0.05, 0.1, 0.2)]
    return run_cases(cases, 'fibre_modulus_3d', stop=0.4, window=0.2)


def large_deformation_posture():
    """The posture sweep of the large-strain section (elongation −0.3 … 0.3, 800 Pa):
    about 3 minutes."""
    cases = [({'elongation': e, 'large_deformation': True}, {'large_deformation': 'true', 'elongation': e}, 800.0)
             for e in (-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3)]
    rows = run_cases(cases, 'large_deformation_posture')
    plot_sweep(rows, 'elongation', 'large_deformation_posture', 'elongation (strain), large-strain law')
    return rows


def poisson():
    """The 2D section with the in-plane Poisson ratio ν_p = 0.9 in every layer (Zhang's
    continuum models; README, Calibration): the stiffness scaled, linear and with the
    large-strain law; about 3 minutes."""
    nu = {f'{layer}.nu_p': 0.9 for layer in E_P}
    cases = [({'nu_p': 'default', 'E_p_scale': 1.0, 'large_deformation': False}, {}, 800.0)]
    for large in (False, True):
        for f in ((0.35, 0.5, 0.7, 1.0) if large else (0.5, 0.7, 1.0, 1.4, 2.0)):
            s = dict(nu, **{f'{layer}.E_p': v * f for layer, v in E_P.items()})
            if large:
                s['large_deformation'] = 'true'
            cases.append(({'nu_p': 0.9, 'E_p_scale': f, 'large_deformation': large}, s, 800.0))
    return run_cases(cases, 'poisson')


def low_mode_damping():
    """How much damping the fold's first mode (f1 = 87.6 Hz) can carry and still be the one
    the flow drives (README, Calibration): Rayleigh a = 0 with b stepped, a small a at the
    default b, and the a = 0 cycle over pressure; about 1 minute."""
    cases = [({'rayleigh_alpha': 0.0, 'rayleigh_beta': b}, {'rayleigh_alpha': 0.0, 'rayleigh_beta': b}, 800.0)
             for b in (2e-5, 3e-5, 3.5e-5, 5e-5)]
    cases += [({'rayleigh_alpha': a, 'rayleigh_beta': 3e-5}, {'rayleigh_alpha': a}, 800.0) for a in (2.0, 5.0)]
    cases += [({'rayleigh_alpha': 0.0, 'rayleigh_beta': 3e-5}, {'rayleigh_alpha': 0.0}, p)
              for p in (600.0, 700.0, 900.0, 1000.0)]
    return run_cases(cases, 'low_mode_damping')


def contact_stiffness():
    """The penalty's stiffness (default 1e8 Pa/m) over two decades at 800 Pa: F0 and the
    flow hardly move; the closed quotient counts the slices in contact, so a softer penalty,
    letting the folds overlap longer, raises it (README, Calibration); about 30 s."""
    cases = [({'contact_stiffness': k}, {'contact_stiffness': k}, 800.0) for k in (1e7, 3e7, 1e8, 3e8, 1e9)]
    return run_cases(cases, 'contact_stiffness')


def air_and_collision():
    """Two pieces of physics the quasi-steady, elastic-contact default leaves out, each
    opt-in (README, Glottal air inertance; Contact damping): the glottal air's mass
    (`glottal_inertance`) at 700-900 Pa and at Δt/2, Δt/4, and Hunt-Crossley contact
    damping (`contact_damping` ξ, 0.3-30 s/m) at 800 Pa, ξ = 10 s/m at 700 Pa and Δt/2;
    both together. About 2 minutes."""
    dt = 1.0 / 44100
    cases = [({'glottal_inertance': 'false'}, {}, 800.0)]
    cases += [({'glottal_inertance': 'true'}, {'glottal_inertance': 'true'}, p)
              for p in (700.0, 750.0, 800.0, 850.0, 900.0)]
    cases += [({'glottal_inertance': 'true', 'dt': dt / f}, {'glottal_inertance': 'true', 'dt': dt / f}, 800.0)
              for f in (2, 4)]
    cases += [({'contact_damping': x}, {'contact_damping': x}, 800.0) for x in (0.3, 1.0, 3.0, 10.0, 30.0)]
    cases += [({'contact_damping': 10.0}, {'contact_damping': 10.0}, 700.0),
              ({'contact_damping': 10.0, 'dt': dt / 2}, {'contact_damping': 10.0, 'dt': dt / 2}, 800.0),
              ({'contact_damping': 10.0, 'glottal_inertance': 'true'},
               {'contact_damping': 10.0, 'glottal_inertance': 'true'}, 800.0)]
    return run_cases(cases, 'air_and_collision')


def slices():
    """The glottis's coronal slices (`n_slices`, default 16) halved and doubled at 800 Pa:
    is the flow and contact quadrature along the fold converged? About 20 s."""
    cases = [({'n_slices': n}, {'n_slices': n}, 800.0) for n in (4, 8, 16, 32)]
    return run_cases(cases, 'slices')


def slice_closure():
    """Where along the fold the glottis closes (`vocalfold simulate --slices-out`): each
    coronal slice's closed fraction over the last part of a run at 800 Pa, the 2D default
    (0.5 s, last 0.3 s), the same with a polyp on the left fold, and the 3D default (0.25 s,
    last 0.15 s), against the `closed`
    output (every slice closed at once) and the flow's open quotient (Q above 5 % of its
    peak). Writes results/source/slice_closure.csv and .png; about 2.5 minutes."""
    polyp = {'left.polyp': 'true', 'left.polyp.B': 1e-3, 'left.polyp.C': 1e-3}  # the one that phonates (Polyp)
    cases = [('2D', {}, 0.5, 0.3), ('2D, left polyp B = C = 1 mm', polyp, 0.5, 0.3),
             ('3D', {'model_dim': 3}, 0.25, 0.15)]

    def run(case):
        name, settings, stop, window = case
        tag = name.split(',')[0] + ('_polyp' if 'polyp' in name else '')
        out = os.path.join(OUT, 'runs', f'slice_closure_{tag}.csv')
        sl = os.path.join(OUT, 'runs', f'slice_closure_{tag}_slices.csv')
        os.makedirs(os.path.dirname(out), exist_ok=True)
        args = [EXE, 'simulate', '--quiet', '--stop-time', str(stop), '--out', out, '--slices-out', sl]
        for k, v in {**BASE, **settings}.items():
            args += ['--set', f'{k}={v}']
        subprocess.run(args, check=True)
        d = np.genfromtxt(out, delimiter=',', names=True, deletechars='')
        e = np.genfromtxt(sl, delimiter=',', names=True, deletechars='')
        os.remove(out)
        os.remove(sl)
        late = d['time'] >= stop - window
        n = int(e['slice'].max()) + 1
        closed = e['closed'].reshape(-1, n)[late]
        z, width = e['z'][:n], e['width'][:n]
        q = d['Q'][late]
        # The fold length: a 2D section's slice widths sum to it; a 3D fold's interior
        # planes reach half-way to their neighbours and to the fixed end planes at 0 and L.
        length = float(width.sum()) if name.startswith('2D') else float(2 * width.sum() - z[-1] + z[0])
        return name, dict(z=z, width=width, fraction=closed.mean(axis=0), length=length,
                          all_closed=float(np.all(closed == 1, axis=1).mean()),
                          closed_output=float(d['closed'][late].mean()),
                          open_quotient=float(np.mean(q > 0.05 * q.max())))

    with cf.ThreadPoolExecutor(2) as ex:
        res = dict(ex.map(run, cases))
    rows = []
    for name, r in res.items():
        merged = r['z'].max() < 0.5 * r['length']  # a mirror-symmetric section: z and L − z are one slice
        for j, (z, w, f) in enumerate(zip(r['z'], r['width'], r['fraction'])):
            rows.append({'model': name, 'slice': j, 'z_m': z, 'width_m': w, 'mirrored': int(merged),
                         'closed_fraction': f, 'all_slices_closed': r['all_closed'],
                         'closed_output': r['closed_output'], 'open_quotient': r['open_quotient']})
        print(f'  {name}: closed fraction per slice '
              + ' '.join(f'{f:.2f}' for f in r['fraction'])
              + f"; all at once {r['all_closed']:.3f} (`closed` {r['closed_output']:.3f}); "
              f"open quotient (Q > 5 % of peak) {r['open_quotient']:.2f}", flush=True)
    with open(os.path.join(OUT, 'slice_closure.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for name, r in res.items():
        zl = r['z'] / r['length']
        fr = r['fraction']
        if r['z'].max() < 0.5 * r['length']:
            zl, fr = np.concatenate([zl, 1 - zl[::-1]]), np.concatenate([fr, fr[::-1]])
        ax.plot(zl, fr, 'o-', label=f"{name} (all at once {r['all_closed']:.2f}, OQ {r['open_quotient']:.2f})")
    ax.set_xlabel('z / L (fixed ends at 0 and 1)')
    ax.set_ylabel('fraction of the time closed')
    ax.set_title('Where the glottis closes, default at 800 Pa')
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, 'slice_closure.png'), dpi=120)
    return rows


# The set of a random search with the faces loaded (stop 27; README, Calibration):
# log-uniform cover / ligament / body E_p 0.9–2.5 / 1.5–4 / 3–8 kPa, rayleigh_beta
# 3–6e-5 s, uniform rest gap −0.06…+0.04 mm and fold length 1.4–1.8 cm, 800 Pa.
FACES_SEARCHED = {'cover.E_p': 1119, 'ligament.E_p': 1932, 'body.E_p': 6401, 'rest_gap': -2.71e-05,
                  'rayleigh_beta': 3.68e-05, 'fold_length': 0.0143}


def face_pressures():
    """The section's inferior and superior faces loaded by the sub- and supraglottal
    pressures (face_pressures = true): the default, the folds just touching at rest
    (rest gap 0) over pressure and its convergence (dt/2, half the element size, the
    1e-9 noise floor), the searched set; about 1.5 minutes."""
    faces = {'face_pressures': 'true'}
    touching = dict(faces, rest_gap=0.0)
    searched = dict(faces, **FACES_SEARCHED)
    half_dt = {'dt': 0.5 / 44100}
    cases = [({'case': 'default'}, {}, 800.0), ({'case': 'default, faces'}, faces, 800.0)]
    cases += [({'case': 'faces, rest gap 0'}, touching, p) for p in (500.0, 600.0, 700.0, 800.0, 900.0, 1000.0)]
    cases += [({'case': 'faces, rest gap 0, p_sub × (1 + 1e-9)'}, touching, 800.0 * (1 + 1e-9)),
              ({'case': 'faces, rest gap 0, dt/2'}, dict(touching, **half_dt), 800.0),
              ({'case': 'faces, rest gap 0, mesh 0.15 mm'}, dict(touching, mesh_size=1.5e-4), 800.0),
              ({'case': 'faces, rest gap +0.05 mm'}, dict(faces, rest_gap=5e-5), 800.0),
              ({'case': 'faces, rest gap -0.05 mm'}, dict(faces, rest_gap=-5e-5), 800.0)]
    cases += [({'case': 'faces, searched set'}, searched, p) for p in (700.0, 800.0, 900.0)]
    cases += [({'case': 'faces, searched set, dt/2'}, dict(searched, **half_dt), 800.0),
              ({'case': 'faces, searched set, mesh 0.15 mm'}, dict(searched, mesh_size=1.5e-4), 800.0)]
    return run_cases(cases, 'face_pressures')


# The published longitudinal shear modulus of the cover (PARAMETERS.md: Alipour, Berry &
# Titze 2000, 10 kPa; the default's calibrated 3 kPa) with the faces loaded and the folds
# just touching at rest: the set on which the 2D section and the 3D fold meet (stop 28).
COVER_GZ_PUBLISHED = {'face_pressures': 'true', 'rest_gap': 0.0, 'cover.G_z': 10000.0}
# And the cover's transverse modulus at its published value too (PARAMETERS.md: E_p 2.041
# kPa, Alipour, Berry & Titze 2000; the default's calibrated 1.1 kPa).
COVER_PUBLISHED = dict(COVER_GZ_PUBLISHED, **{'cover.E_p': 2041.0})


def cover_shear_3d():
    """The 2D section against the 3D fold with the cover's published G_z and the faces
    loaded (COVER_GZ_PUBLISHED): the 2D pressure sweep, its convergence (dt/2, half the
    element size, the 1e-9 noise floor) and asymmetry; the 3D fold at full order (800 Pa)
    and reduced (400 modes, the basis cached in results/source/cache) over pressure and
    cover G_z, and at a finer mesh; the same with the cover's E_p published too
    (COVER_PUBLISHED); 0.5 s 2D runs over the last 0.3 s, 0.4 s 3D runs over the last
    0.2 s. About 20 minutes on two cores."""
    base = COVER_GZ_PUBLISHED
    half_dt = {'dt': 0.5 / 44100}
    cases = [({'model': '2D', 'case': 'published cover G_z, faces, rest gap 0'}, base, p)
             for p in (500.0, 600.0, 700.0, 800.0, 900.0, 1000.0, 1200.0, 1500.0)]
    cases += [({'model': '2D', 'case': 'the same, p_sub × (1 + 1e-9)'}, base, 800.0 * (1 + 1e-9)),
              ({'model': '2D', 'case': 'the same, dt/2'}, dict(base, **half_dt), 800.0),
              ({'model': '2D', 'case': 'the same, mesh 0.15 mm'}, dict(base, mesh_size=1.5e-4), 800.0),
              ({'model': '2D', 'case': 'the same, right.stiffness_factor 0.85'},
               dict(base, **{'right.stiffness_factor': 0.85}), 800.0),
              ({'model': '2D', 'case': 'the same, right.stiffness_factor 0.7'},
               dict(base, **{'right.stiffness_factor': 0.7}), 800.0),
              ({'model': '2D', 'case': 'published cover G_z, faces not loaded'},
               dict(base, face_pressures='false'), 800.0),
              ({'model': '2D', 'case': 'published cover G_z, faces, default rest gap'},
               {k: v for k, v in base.items() if k != 'rest_gap'}, 800.0)]
    cases += [({'model': '2D', 'case': 'published cover E_p and G_z, faces, rest gap 0'}, COVER_PUBLISHED, p)
              for p in (600.0, 700.0, 800.0, 900.0, 1000.0, 1200.0)]
    rows = run_cases(cases, 'cover_shear_2d')
    cache = os.path.join(OUT, 'cache')
    reduced = dict(base, **THREE_D, reduction=1, n_modes=400, cache_dir=cache)
    cases = [({'model': '3D full', 'case': 'published cover G_z, faces, rest gap 0'}, dict(base, **THREE_D), 800.0)]
    cases += [({'model': '3D reduced 400', 'case': 'published cover G_z, faces, rest gap 0'}, reduced, p)
              for p in (600.0, 700.0, 800.0, 900.0, 1000.0, 1200.0)]
    cases += [({'model': '3D reduced 400', 'case': f'cover G_z {g / 1000:g} kPa, faces, rest gap 0'},
               dict(reduced, **{'cover.G_z': g}), 800.0) for g in (3000.0, 6000.0, 15000.0)]
    cases += [({'model': '3D reduced 400', 'case': 'published cover G_z, faces not loaded'},
               dict(reduced, face_pressures='false'), 800.0)]
    # Both cover constants published (COVER_PUBLISHED): the section over pressure, the
    # 3D fold at full order and reduced.
    cases += [({'model': '3D full', 'case': 'published cover E_p and G_z, faces, rest gap 0'},
               dict(COVER_PUBLISHED, **THREE_D), 800.0)]
    cases += [({'model': '3D reduced 400', 'case': 'published cover E_p and G_z, faces, rest gap 0'},
               dict(reduced, **COVER_PUBLISHED), p) for p in (800.0, 900.0, 1000.0)]
    # The 3D fold's own mesh convergence (2-3 minutes each, the basis not cached).
    cases += [({'model': '3D reduced 400', 'case': f'published cover G_z, faces, rest gap 0, {name}'},
               dict({k: v for k, v in reduced.items() if k != 'cache_dir'}, **mesh), 800.0)
              for name, mesh in (('mesh 0.32 mm', {'mesh_size': 3.2e-4}), ('z 0.5 mm', {'z_size': 5e-4}))]
    rows += run_cases(cases, 'cover_shear_3d', stop=0.4, window=0.2)
    plot_cover_shear(rows)
    return rows


def plot_cover_shear(rows):
    """results/source/cover_shear.png: F0 and mean flow against p_sub of each model and
    set of `cover_shear_3d` (the pressure sweeps; a blow-up marked at the bottom)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
    series = {}
    for r in rows:
        if r['case'].endswith('faces, rest gap 0'):
            series.setdefault((r['model'], r['case']), []).append(r)
    for (model, case), rs in sorted(series.items()):
        rs = sorted(rs, key=lambda r: r['p_sub'])
        label = f"{model}, {case.split(',')[0]}"
        for a, key in zip(ax, ('F0_Hz', 'mean_flow_cm3_s')):
            ok = [r for r in rs if key in r]
            line, = a.plot([r['p_sub'] for r in ok], [r[key] for r in ok], 'o-', label=label)
            bad = [r['p_sub'] for r in rs if 'error' in r]
            a.plot(bad, [0] * len(bad), 'x', color=line.get_color())
    ax[0].axhspan(100, 150, color='g', alpha=0.1, label='issue 6: 100-150 Hz')
    ax[1].axhspan(100, 300, color='g', alpha=0.1)
    for a, y in zip(ax, ('F0 [Hz]', 'mean flow [cm³/s]')):
        a.set_xlabel('p_sub [Pa]')
        a.set_ylabel(y)
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(OUT, 'cover_shear.png'), dpi=110)
    plt.close(fig)


# Issue 6's targets at 800 Pa (no tract): F0 [Hz], mean and AC flow [cm³/s], CQ, OQ,
# MFDR [L/s²], pulses per cycle (one), jitter (regular).
TARGETS = {'F0_Hz': (100, 150), 'mean_flow_cm3_s': (100, 300), 'ac_flow_cm3_s': (200, 500),
           'closed_quotient': (0.2, 0.5), 'open_quotient': (0.5, 0.8), 'mfdr_L_s2': (150, 700),
           'pulses_per_cycle': (0, 1.05), 'jitter': (0, 0.02)}


def targets_met(row):
    """How many of TARGETS the row's metrics meet (0 for a failed run or a fold at rest,
    AC below 10 cm³/s: a resting fold's steady leak meets the mean-flow band alone)."""
    if 'error' in row or float(row.get('ac_flow_cm3_s', 0)) < 10:
        return 0
    return sum(1 for k, (lo, hi) in TARGETS.items() if k in row and lo <= float(row[k]) <= hi)


def cover_shear_search(count=120, seed=28):
    """A random search around COVER_GZ_PUBLISHED in the 2D section at 800 Pa (faces
    loaded): log-uniform cover / ligament / body E_p 1-4 / 1.5-6 / 3-10 kPa (PARAMETERS.md
    2.0 / 3.3 / 4.0), cover G_z 8-15 kPa, ligament G_z 5-20 kPa, rayleigh_beta 2-6e-5 s,
    uniform rest gap -0.05...+0.05 mm and fold length 1.2-1.7 cm; 0.5 s runs over the last
    0.3 s, each row with the count of issue 6's targets met; about 4 minutes."""
    rng = random.Random(seed)
    cases = []
    for i in range(count):
        st = {'face_pressures': 'true',
              'cover.E_p': round(log_uniform(rng, 1000, 4000)), 'ligament.E_p': round(log_uniform(rng, 1500, 6000)),
              'body.E_p': round(log_uniform(rng, 3000, 10000)), 'cover.G_z': round(log_uniform(rng, 8000, 15000)),
              'ligament.G_z': round(log_uniform(rng, 5000, 20000)),
              'rayleigh_beta': round(log_uniform(rng, 2e-5, 6e-5), 7),
              'rest_gap': round(rng.uniform(-5e-5, 5e-5), 7), 'fold_length': round(rng.uniform(0.012, 0.017), 4)}
        cases.append((dict(st, case=i), st, 800.0))
    rows = run_cases(cases, 'cover_shear_search')
    for r in rows:
        r['targets_met'] = targets_met(r)
    write_rows(rows, 'cover_shear_search')
    best = sorted(rows, key=lambda r: -r['targets_met'])[:5]
    for r in best:
        print(r['targets_met'], {k: r.get(k) for k in ('case', 'F0_Hz', 'mean_flow_cm3_s', 'ac_flow_cm3_s',
                                                        'closed_quotient', 'mfdr_L_s2', 'pulses_per_cycle')})
    return rows


def published_cover_onset(count=90, seed=29, p_max=1200.0):
    """The linear onset (`vocalfold onset --find-onset`, Craig-Bampton 160 modes) of
    random sets with PARAMETERS.md's cover (E_p 2.041 kPa, G_z 10 kPa) and the faces
    loaded: log-uniform ligament / body E_p 0.85-4 / 2-10 kPa, ligament / body G_z 3-40 /
    4-40 kPa; uniform elongation -0.15...0.1, rest gap -0.05...+0.05 mm, fold length
    1.3-1.8 cm, rayleigh_beta 2-4e-5 s; seed 29. Which root leads: does any set go
    unstable first on a low mode (below 160 Hz), where a cycle would start from its own
    onset rather than be carried by collision? About 10 minutes on two cores."""
    from onset_scan import find_onset
    rng = random.Random(seed)
    sets = []
    for _ in range(count):
        sets.append({**BASE, 'cover.E_p': 2041, 'cover.G_z': 10000, 'face_pressures': 'true',
                     'ligament.E_p': round(log_uniform(rng, 850, 4000)),
                     'body.E_p': round(log_uniform(rng, 2000, 10000)),
                     'ligament.G_z': round(log_uniform(rng, 3000, 40000)),
                     'body.G_z': round(log_uniform(rng, 4000, 40000)),
                     'elongation': round(rng.uniform(-0.15, 0.1), 3), 'rest_gap': round(rng.uniform(-5e-5, 5e-5), 7),
                     'fold_length': round(rng.uniform(0.013, 0.018), 4),
                     'rayleigh_beta': float(f'{rng.uniform(2e-5, 4e-5):.3g}')})
    rows = []
    with cf.ThreadPoolExecutor(2) as ex:
        for i, (p, f, note) in enumerate(ex.map(lambda st: find_onset(st, p_max, 160), sets)):
            rows.append(dict(set=i, **sets[i], onset_pa=p, frequency_hz=f, note=note))
            print(f'  [{i + 1}/{count}] onset', f'{p:.0f} Pa at {f:.1f} Hz' if p != '' else note, flush=True)
    write_rows(rows, 'published_cover_onset')
    found = [r for r in rows if r['onset_pa'] != '']
    freqs = sorted(float(r['frequency_hz']) for r in found)
    summary = {'sets': count, 'with_onset': len(found), 'below_160_Hz': sum(f < 160 for f in freqs),
               'frequency_min_median_max_Hz': [freqs[0], freqs[len(freqs) // 2], freqs[-1]] if freqs else []}
    print(summary)
    return summary


def large_strain_published_cover():
    """PARAMETERS.md's cover (stop 28's two-model set: 126 Hz in 2D and 3D) with the
    coronal-plane large-strain law: the stiffening constant b = 0 (the default: a
    compressible neo-Hookean law), 0.5 and 2, then at b = 0 one lever at a time (cover E_p,
    every G_z halved, a longer fold, a softer ligament, an open rest gap, every E_p
    × 0.4) and the default fold for reference (README, Calibration); 800 Pa, about
    3 minutes on two cores."""
    large = dict(COVER_PUBLISHED, large_deformation='true')
    cases = [({'case': f'strain_stiffening {b:g}'}, dict(large, strain_stiffening=b), 800.0) for b in (0.0, 0.5, 2.0)]
    levers = [('cover.E_p 1 kPa', {'cover.E_p': 1000.0}), ('cover.E_p 1.4 kPa', {'cover.E_p': 1400.0}),
              ('every G_z halved', {'cover.G_z': 5000.0, 'ligament.G_z': 4000.0, 'body.G_z': 5750.0}),
              ('fold_length 1.8 cm', {'fold_length': 0.018}), ('ligament.E_p 850 Pa', {'ligament.E_p': 850.0}),
              ('rest_gap +0.1 mm', {'rest_gap': 1e-4}),
              ('every E_p x 0.4', {'cover.E_p': 816.0, 'ligament.E_p': 680.0, 'body.E_p': 2000.0})]
    cases += [({'case': f'strain_stiffening 0, {name}'}, dict(large, strain_stiffening=0.0, **lever), 800.0)
              for name, lever in levers]
    cases += [({'case': 'strain_stiffening 2, every E_p x 0.4'},
               dict(large, strain_stiffening=2.0, **levers[-1][1]), 800.0),
              ({'case': 'default fold, large strain, strain_stiffening 0'},
               {'large_deformation': 'true', 'strain_stiffening': 0.0}, 800.0)]
    return run_cases(cases, 'large_strain_published_cover')


def similarity():
    """The fold's similarity law (README, Calibration): every modulus and fibre stress × s
    (both `stiffness_factor`s) with P_sub × s keeps the static shape (p/E), so F0 should
    scale as √s and the flows as √P_sub, and a density × 2 should divide F0 by √2; linear
    and large-strain sections, each case against its reference at the same p/E (s = 1 at
    P_ref); and the 3D fold (reduced, 400 modes). About 2.5 minutes on two cores."""
    from variables_table import rows as variables
    # Each layer's density doubled from its modelDescription.xml start value.
    heavy = {name: 2.0 * float(start) for name, _, _, _, start, *_ in variables()
             if name in {f'{layer}.rho' for layer in E_P}}
    # (law, stiffness scale s, density scale, P_ref): P_sub = s · P_ref; s = 0.571 ≈ 800/1400
    # brings the large-strain fold's 1,400 Pa cycle, the top of its window, to 800 Pa.
    plan = [('linear', 1.0, 1.0, 800.0), ('linear', 0.5, 1.0, 800.0), ('linear', 0.571, 1.0, 800.0),
            ('linear', 2.0, 1.0, 800.0), ('linear', 1.0, 2.0, 800.0),
            ('large strain', 1.0, 1.0, 800.0), ('large strain', 0.5, 1.0, 800.0),
            ('large strain', 0.571, 1.0, 800.0), ('large strain', 2.0, 1.0, 800.0),
            ('large strain', 1.0, 1.0, 1400.0), ('large strain', 0.571, 1.0, 1400.0),
            ('large strain', 1.0, 2.0, 800.0),
            ('3D reduced 400', 1.0, 1.0, 800.0), ('3D reduced 400', 0.5, 1.0, 800.0)]
    cases = []
    for law, f, rho, p_ref in plan:
        settings = {'left.stiffness_factor': f, 'right.stiffness_factor': f}
        if law == 'large strain':
            settings['large_deformation'] = 'true'
        if law == '3D reduced 400':
            settings.update(THREE_D, reduction=1, n_modes=400, cache_dir=os.path.join(OUT, 'cache'))
        if rho != 1.0:
            settings.update(heavy)
        cases.append(({'law': law, 'stiffness_scale': f, 'density_scale': rho, 'p_ref': p_ref},
                      settings, round(f * p_ref)))
    rows = run_cases(cases, 'similarity')
    # Each case against its reference (stiffness and density 1 at p_ref): the law's predictions.
    ref = {(r['law'], r['p_ref']): r for r in rows
           if r['stiffness_scale'] == 1.0 and r['density_scale'] == 1.0 and 'F0_Hz' in r}
    for r in rows:
        base = ref.get((r['law'], r['p_ref']))
        if base is None or 'F0_Hz' not in r:
            continue
        flow = math.sqrt(r['p_sub'] / base['p_sub'])
        r['F0_predicted_Hz'] = base['F0_Hz'] * math.sqrt(r['stiffness_scale'] / r['density_scale'])
        r['mean_flow_predicted_cm3_s'] = base['mean_flow_cm3_s'] * flow
        r['ac_flow_predicted_cm3_s'] = base['ac_flow_cm3_s'] * flow
    write_rows(rows, 'similarity')
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('what', nargs='?', default='all')
    ap.add_argument('--base', action='append', default=[], type=name_value, metavar='NAME=VALUE',
                    help='a parameter set in every case (repeatable)')
    ap.add_argument('--out-dir', help='where the CSVs, plots and report go (default results/source)')
    a = ap.parse_args()
    global OUT
    if a.out_dir:
        OUT = os.path.abspath(a.out_dir)
    BASE.update(a.base)
    os.makedirs(OUT, exist_ok=True)
    parts = {'sensitivity': sensitivity, 'posture': posture, 'pressure': pressure,
             'asymmetry': asymmetry, 'convergence': convergence, 'report': report,
             'large-deformation': large_deformation, 'large-deformation-search': large_deformation_search,
             'longitudinal-3d': longitudinal_3d, 'fibre-modulus-3d': fibre_modulus_3d, 'poisson': poisson,
             'large-deformation-posture': large_deformation_posture, 'low-mode-damping': low_mode_damping,
             'contact-stiffness': contact_stiffness, 'slices': slices, 'slice-closure': slice_closure,
             'air-and-collision': air_and_collision, 'face-pressures': face_pressures,
             'cover-shear-3d': cover_shear_3d, 'cover-shear-search': cover_shear_search,
             'published-cover-onset': published_cover_onset,
             'large-strain-published-cover': large_strain_published_cover, 'similarity': similarity}
    # `all` is the calibration of the default (linear) fold; every other study (the
    # large-strain comparison, the searches, the 3D ones) runs by name.
    calibration = ('sensitivity', 'posture', 'pressure', 'asymmetry', 'convergence')
    chosen = {k: parts[k] for k in calibration} if a.what == 'all' else {a.what: parts[a.what]}
    if a.what == 'report':
        report()
        return
    summary = {'base': dict(BASE)}
    for name, fn in chosen.items():
        print(f'{name}:', flush=True)
        summary[name] = fn()
    report()
    with open(os.path.join(OUT, f'summary_{a.what}.json'), 'w') as f:
        json.dump(summary, f, indent=1, default=float)


def fmt(row, key, digits=0):
    v = row.get(key)
    if v in (None, ''):
        return '–'
    return f'{float(v):.{digits}f}'


def report():
    """results/source/report.md: the tables README quotes, from the CSVs of the sweeps."""
    lines = [f"Every case with {', '.join(f'{k} = {v}' for k, v in BASE.items())} (--base).\n"] if BASE else []

    def table(name, label_keys):
        path = os.path.join(OUT, f'{name}.csv')
        if not os.path.exists(path):
            return
        rows = list(csv.DictReader(open(path)))
        lines.append(f'\n### {name}\n')
        lines.append('| ' + ' | '.join(label_keys) + ' | F0 [Hz] | mean Q | AC Q [cm³/s] | CQ | MFDR [L/s²] | pulses | probe p-p [mm] | jitter |')
        lines.append('|' + '---|' * (len(label_keys) + 8))
        for r in rows:
            labels = ' | '.join(str(r.get(k, '')) for k in label_keys)
            if r.get('error'):
                lines.append(f"| {labels} | blew up: {r['error'].split('blew up at ')[-1][:22]}… |" + ' |' * 7)
                continue
            lines.append(f"| {labels} | {fmt(r, 'F0_Hz', 1)} | {fmt(r, 'mean_flow_cm3_s')} | {fmt(r, 'ac_flow_cm3_s')} | "
                         f"{fmt(r, 'closed_quotient', 2)} | {fmt(r, 'mfdr_L_s2')} | {fmt(r, 'pulses_per_cycle', 2)} | "
                         f"{fmt(r, 'probe_p2p_mm', 2)} | {fmt(r, 'jitter', 4)} |")

    for par in SENSITIVITY:
        table('sensitivity_' + par.replace('.', '_'), [par])
    table('posture', ['elongation'])
    table('pressure', ['p_sub'])
    table('asymmetry', ['side', 'factor'])
    table('convergence', ['case'])
    with open(os.path.join(OUT, 'report.md'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print(f'wrote {OUT}/report.md')


if __name__ == '__main__':
    main()
