"""The cases of the thesis's polyp studies (Greiss 2015, ch. 4; states from
PARAMETERS.md). A case is a dict of the polyp's factors in SI units plus an id;
the healthy reference of each case is the fold meshed for the same footprint
(A, B, c) with the polyp left off, so that a frequency shift is the polyp's and
not the mesh's."""

import itertools
import math

MM = 1e-3
# The thesis's four states of each factor (PARAMETERS.md, Polyp).
AXIS_STATES = [0.5 * MM, 1.5 * MM, 2.5 * MM, 3.5 * MM]
SHIFT_STATES = [0.0, 1.17 * MM, 2.3 * MM, 3.5 * MM]
ALPHA_STATES = [2.0, 3.0, 4.0, 5.0]
FACTORS = ['A', 'B', 'C', 'c', 'alpha']
STATES = {'A': AXIS_STATES, 'B': AXIS_STATES, 'C': AXIS_STATES, 'c': SHIFT_STATES,
          'alpha': ALPHA_STATES}
# Defaults of the factors a design does not vary (modelDescription.xml start values).
DEFAULTS = {'A': 1.5 * MM, 'B': 1.5 * MM, 'C': 1.5 * MM, 'c': 0.0, 'alpha': 3.0}


def case_id(case):
    """A stable id from the factors (the file name of the stored result)."""
    kind = 'healthy' if case.get('healthy') else 'polyp'
    parts = [f"{k}{case[k] / MM:.3f}mm" if k != 'alpha' else f"alpha{case[k]:.2f}"
             for k in FACTORS if k in case]
    return kind + '_' + '_'.join(parts)


def make(**factors):
    case = dict(DEFAULTS)
    case.update(factors)
    case['healthy'] = False
    case['id'] = case_id(case)
    return case


def healthy_reference(case):
    """The healthy fold on `case`'s mesh: only A, B and c shape the mesh."""
    ref = {'A': case['A'], 'B': case['B'], 'c': case['c'], 'healthy': True}
    ref['id'] = case_id(ref)
    return ref


# GF(4) = GF(2)[x]/(x² + x + 1), elements 0, 1, x, x+1 as 0..3: addition is XOR.
_GF4_MUL = [[0, 0, 0, 0], [0, 1, 2, 3], [0, 2, 3, 1], [0, 3, 1, 2]]


def l16_array():
    """Taguchi's L16(4⁵): rows (a, b) over GF(4)², columns a, b, a+b, a+2b, a+3b.
    Every pair of columns holds each of the 16 level pairs exactly once."""
    rows = []
    for a, b in itertools.product(range(4), repeat=2):
        rows.append([a, b, a ^ b, a ^ _GF4_MUL[2][b], a ^ _GF4_MUL[3][b]])
    return rows


def l16():
    return [make(**{f: STATES[f][lvl] for f, lvl in zip(FACTORS, row)}) for row in l16_array()]


def factorial():
    return [make(**{f: STATES[f][lvl] for f, lvl in zip(FACTORS, levels)})
            for levels in itertools.product(range(4), repeat=5)]


# Polyp sizes of the interaction grids: A = B = C = s (mass ∝ s³ where uncut).
GRID_SIZES = [0.5 * MM, 1.0 * MM, 1.5 * MM, 2.0 * MM, 2.5 * MM]


def mass_stiffness():
    """Thesis Fig. 4.2: Δω₁ over polyp mass (size) and stiffness α_P."""
    return [make(A=s, B=s, C=s, alpha=a) for s in GRID_SIZES for a in ALPHA_STATES]


def mass_position():
    """Thesis Fig. 4.5: Δω₁ over polyp mass (size) and position c."""
    return [make(A=s, B=s, C=s, c=c) for s in GRID_SIZES for c in SHIFT_STATES]


ASPECT_RATIOS = [0.25, 0.5, 1.0, 2.0, 4.0]


def aspect():
    """A:B, A:C and B:C from 1:4 to 4:1 at the constant volume of the
    1.5 mm polyp, the third axis held at 1.5 mm."""
    s = 1.5 * MM
    cases = {}
    for p, q in [('A', 'B'), ('A', 'C'), ('B', 'C')]:
        for r in ASPECT_RATIOS:
            c = make(**{p: s * math.sqrt(r), q: s / math.sqrt(r)})
            c['pair'] = f"{p}:{q}"
            c['ratio'] = r
            cases.setdefault(c['id'], c)
    return list(cases.values())


# Pitch-intensity (thesis §4.x): pairs of one healthy and one polyp fold. In
# 2D the polyp is the section through its centre (B, C); two sizes.
PRESSURES = [200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0, 900.0, 1000.0, 1250.0, 1500.0,
             2000.0]
PAIRINGS = {
    'healthy': {},
    'small polyp': {'left.polyp': 'true', 'left.polyp.B': 0.5e-3, 'left.polyp.C': 0.3e-3},
    'large polyp': {'left.polyp': 'true', 'left.polyp.B': 1.0e-3, 'left.polyp.C': 0.6e-3},
}


def pitch_intensity():
    cases = []
    for pairing, settings in PAIRINGS.items():
        for p in PRESSURES:
            cases.append({'kind': 'simulate', 'pairing': pairing, 'p_sub': p,
                          'set': dict(settings), 'healthy': pairing == 'healthy',
                          'id': f"sim_{pairing.replace(' ', '-')}_p{p:.0f}Pa"})
    return cases


DESIGNS = {'l16': l16, 'mass-stiffness': mass_stiffness, 'mass-position': mass_position,
           'aspect': aspect, 'factorial': factorial, 'pitch-intensity': pitch_intensity}


def with_references(cases):
    """The cases and, once each, the healthy references they need."""
    refs = {}
    for c in cases:
        r = healthy_reference(c)
        refs.setdefault(r['id'], r)
    return list(cases) + list(refs.values())
