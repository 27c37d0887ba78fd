"""Tables and plots of the polyp studies: main effects and ANOVA shares (l16,
factorial, and the L16-against-factorial comparison), the Δω₁ contours and
relative influences of the interaction grids (thesis Figs. 4.2, 4.3, 4.5, 4.6),
ω₁..ω₄ against the aspect ratios."""

import csv
import json
from pathlib import Path

import numpy as np

import study_designs as designs

MODES = [f'f{i}_hz' for i in range(1, 5)]


def polyp_rows(rows):
    return [r for r in rows if not r.get('healthy')]


def main_effects(rows, factors=designs.FACTORS, outputs=MODES):
    """{factor: {output: [mean at level 0..3]}} and ANOVA shares SS_f / SS_total."""
    rows = polyp_rows(rows)
    effects, shares = {}, {}
    for out in outputs:
        y = np.array([r[out] for r in rows])
        total = float(((y - y.mean()) ** 2).sum())
        for f in factors:
            levels = designs.STATES[f]
            means = []
            ss = 0.0
            for v in levels:
                sel = np.array([abs(r[f] - v) < 1e-12 for r in rows])
                m = float(y[sel].mean())
                means.append(m)
                ss += sel.sum() * (m - y.mean()) ** 2
            effects.setdefault(f, {})[out] = means
            shares.setdefault(f, {})[out] = float(ss / total) if total > 0 else 0.0
    return effects, shares


def write_effects(effects, shares, path):
    with open(path, 'w', newline='') as fh:
        w = csv.writer(fh)
        w.writerow(['factor', 'output', 'level1', 'level2', 'level3', 'level4', 'range_hz',
                    'anova_share'])
        for f, per in effects.items():
            for out, means in per.items():
                w.writerow([f, out] + [repr(m) for m in means] +
                           [repr(max(means) - min(means)), repr(shares[f][out])])


def plot_main_effects(effects, path, title):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(effects), figsize=(3 * len(effects), 3.4), sharey=False)
    for ax, (f, per) in zip(axes, effects.items()):
        states = designs.STATES[f]
        x = [s * 1e3 for s in states] if f != 'alpha' else states
        for out, means in per.items():
            ax.plot(x, np.array(means) - np.mean(means), 'o-', label=out[:2].replace('f', 'ω'))
        ax.set_xlabel(f"{f} [mm]" if f != 'alpha' else 'α_P')
        ax.grid(alpha=0.3)
    axes[0].set_ylabel('mean − grand mean [Hz]')
    axes[-1].legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def grid_plots(rows, out, x_key, x_label, name):
    """Contour of Δω₁ over (polyp mass, x_key) and the relative influence of each."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    rows = polyp_rows(rows)
    sizes = sorted({r['A'] for r in rows})
    xs = sorted({r[x_key] for r in rows})
    df = np.full((len(sizes), len(xs)), np.nan)
    mass = np.full((len(sizes), len(xs)), np.nan)
    for r in rows:
        i, j = sizes.index(r['A']), xs.index(r[x_key])
        df[i, j] = r['df1_hz']
        mass[i, j] = r['mass_kg']
    m_axis = mass.mean(axis=1) * 1e6  # mg
    xv = np.array(xs) * (1e3 if x_key != 'alpha' else 1.0)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    cs = a1.contourf(xv, m_axis, df, levels=14, cmap='viridis')
    a1.contour(xv, m_axis, df, levels=14, colors='k', linewidths=0.4)
    fig.colorbar(cs, ax=a1, label='Δω₁ = f₁ − f₁(healthy) [Hz]')
    a1.set_xlabel(x_label)
    a1.set_ylabel('polyp mass [mg]')
    a1.set_title(f'{name}: shift of the first mode')
    # Relative influence: the range of the marginal mean of Δω₁ over each factor.
    r_mass = np.nanmax(df.mean(axis=1)) - np.nanmin(df.mean(axis=1))
    r_x = np.nanmax(df.mean(axis=0)) - np.nanmin(df.mean(axis=0))
    total = r_mass + r_x
    a2.bar(['mass', x_label.split(' ')[0]], [r_mass / total, r_x / total], color=['C0', 'C1'])
    a2.set_ylabel('share of the Δω₁ range of the marginal means')
    a2.set_title('relative influence')
    fig.tight_layout()
    fig.savefig(out / f'{name}.png', dpi=120)
    plt.close(fig)
    influence = {'mass_range_hz': float(r_mass), f'{x_key}_range_hz': float(r_x),
                 'mass_share': float(r_mass / total), f'{x_key}_share': float(r_x / total)}
    (out / 'influence.json').write_text(json.dumps(influence, indent=2))
    return influence


def aspect_plot(rows, out):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    rows = polyp_rows(rows)
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6), sharey=True)
    for ax, pair in zip(axes, ['A:B', 'A:C', 'B:C']):
        p, q = pair.split(':')
        third = ({'A', 'B', 'C'} - {p, q}).pop()
        s = designs.DEFAULTS[third]
        sel = sorted([r for r in rows if abs(r[third] - s) < 1e-12
                      and abs(r[p] * r[q] - s * s) < 1e-6 * s * s], key=lambda r: r[p] / r[q])
        ratio = [r[p] / r[q] for r in sel]
        for k in range(1, 5):
            ax.semilogx(ratio, [r[f'df{k}_hz'] for r in sel], 'o-', label=f'ω{k}')
        ax.set_xlabel(f'{pair} (constant volume, third axis 1.5 mm)')
        ax.set_xticks(designs.ASPECT_RATIOS)
        ax.set_xticklabels(['1:4', '1:2', '1:1', '2:1', '4:1'])
        ax.minorticks_off()
        ax.grid(alpha=0.3)
    axes[0].set_ylabel('shift against the healthy fold [Hz]')
    axes[-1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / 'aspect.png', dpi=120)
    plt.close(fig)


CMH2O = 98.0665  # Pa
# Excised larynges: F0 rises 2–6 Hz per cmH₂O of subglottal pressure (thesis ref. 45;
# issue 6's anchor).
SLOPE_ANCHOR = (2.0, 6.0)


def phonates(r):
    """A self-sustained oscillation: the run finished, at least five cycles in the
    window, and an AC flow of at least 10 % of the mean flow."""
    return (r.get('status') == 'ok' and r.get('cycles', 0) >= 5 and r.get('mean_flow_cm3_s', 0) > 0
            and r['ac_flow_cm3_s'] >= 0.1 * r['mean_flow_cm3_s'])


def pitch_intensity(rows, out):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    summary = {}
    for pairing in dict.fromkeys(r['pairing'] for r in rows):
        sel = sorted([r for r in rows if r['pairing'] == pairing], key=lambda r: r['p_sub'])
        ok = [r for r in sel if phonates(r)]
        p = np.array([r['p_sub'] for r in ok]) / CMH2O
        f0 = np.array([r['F0_Hz'] for r in ok])
        ac = np.array([r['ac_flow_cm3_s'] for r in ok])
        a1.plot(p, f0, 'o-', label=pairing)
        a2.plot(p, ac, 'o-', label=pairing)
        fit = [r for r in ok if r['p_sub'] <= 1000.0]
        slope = None
        if len(fit) >= 2:
            slope = float(np.polyfit([r['p_sub'] / CMH2O for r in fit],
                                     [r['F0_Hz'] for r in fit], 1)[0])
        summary[pairing] = {
            'phonating_pressures_pa': [r['p_sub'] for r in ok],
            'not_phonating': {f"{r['p_sub']:.0f}": r.get('status') for r in sel if not phonates(r)},
            'F0_hz': {f"{r['p_sub']:.0f}": r['F0_Hz'] for r in ok},
            'ac_flow_cm3_s': {f"{r['p_sub']:.0f}": r['ac_flow_cm3_s'] for r in ok},
            # How much of the glottis length closes (the mean of the `closed_fraction` output).
            'closed_fraction_mean': {f"{r['p_sub']:.0f}": r.get('closed_fraction_mean') for r in ok},
            'slope_hz_per_cmh2o_200_1000pa': slope,
            'slope_within_anchor': None if slope is None else
            bool(SLOPE_ANCHOR[0] <= slope <= SLOPE_ANCHOR[1]),
        }
    a1.set_xlabel('subglottal pressure [cmH₂O]')
    a1.set_ylabel('F0 [Hz]')
    a1.set_title('pitch (phonating runs only)')
    a2.set_xlabel('subglottal pressure [cmH₂O]')
    a2.set_ylabel('AC flow [cm³/s] (intensity proxy, no tract)')
    a2.set_title('intensity proxy')
    for a in (a1, a2):
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / 'pitch-intensity.png', dpi=120)
    plt.close(fig)
    summary['slope_anchor_hz_per_cmh2o'] = list(SLOPE_ANCHOR)
    (out / 'summary.json').write_text(json.dumps(summary, indent=2))
    return summary


def analyse(name, rows, out):
    out = Path(out)
    if name == 'pitch-intensity':
        pitch_intensity(rows, out)
        return
    if name in ('l16', 'factorial'):
        effects, shares = main_effects(rows)
        write_effects(effects, shares, out / 'main_effects.csv')
        plot_main_effects(effects, out / 'main_effects.png',
                          f"{name}: main effects on ω₁..ω₄ (3D fold)")
        if name == 'factorial':
            l16_table = out.parent / 'study-l16' / 'table.csv'
            compare_with_l16(rows, l16_table, out / 'l16_vs_factorial.csv')
    elif name == 'mass-stiffness':
        grid_plots(rows, out, 'alpha', 'α_P (E = α_P E_L)', 'mass-stiffness')
    elif name == 'mass-position':
        grid_plots(rows, out, 'c', 'c [mm] toward the anterior wall', 'mass-position')
    elif name == 'aspect':
        aspect_plot(rows, out)


def read_table(path):
    with open(path) as fh:
        rows = list(csv.DictReader(fh))
    for r in rows:
        for k, v in list(r.items()):
            if k in ('id', 'pair'):
                continue
            if k == 'healthy':
                r[k] = v == 'True'
            elif v != '':
                r[k] = float(v)
            else:
                r[k] = None
    return rows


def compare_with_l16(rows, l16_table, path):
    """Main effects and ANOVA shares of the L16 subset against the full factorial."""
    full_eff, full_share = main_effects(rows)
    l16_ids = {c['id'] for c in designs.l16()}
    sub = [r for r in rows if r['id'] in l16_ids]
    l16_eff, l16_share = main_effects(sub)
    with open(path, 'w', newline='') as fh:
        w = csv.writer(fh)
        w.writerow(['factor', 'output', 'range_l16_hz', 'range_factorial_hz', 'share_l16',
                    'share_factorial', 'rank_l16', 'rank_factorial'])
        for out in MODES:
            rank = lambda sh: {f: i + 1 for i, f in enumerate(
                sorted(sh, key=lambda f: -sh[f][out]))}
            r16, rf = rank(l16_share), rank(full_share)
            for f in designs.FACTORS:
                w.writerow([f, out, repr(max(l16_eff[f][out]) - min(l16_eff[f][out])),
                            repr(max(full_eff[f][out]) - min(full_eff[f][out])),
                            repr(l16_share[f][out]), repr(full_share[f][out]), r16[f], rf[f]])
