"""Writes the Model Exchange state variables of modelDescription/modelDescription.xml
(the block between the two `me-states` comments) and checks it. The reduced fold's
coordinates are the continuous states: for each fold, q[i] (coordinate i of the
diagonalised basis, in metres of medial displacement) and qdot[i] = der(q[i]), and
der(qdot[i]). Their number
is fixed here, as FMI 2.0 requires: N = n_modes + 2 × (medial nodes) at the default
mesh and profile (40 + 34 = 74 per fold); the FMU refuses Model Exchange with settings
that give another N.

    python tests/python/me_states.py [--check]
"""
import os
import re
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))
XML = os.path.join(ROOT, 'modelDescription', 'modelDescription.xml')
N = 74
FOLDS = (('left', 10000), ('right', 20000))
BEGIN, END = '<!-- me-states: begin (tests/python/me_states.py) -->', '<!-- me-states: end -->'


def variables():
    for fold, base in FOLDS:
        for i in range(1, N + 1):
            yield (f'{fold}.q[{i}]', base + i - 1, None, 'm',
                   f'Reduced coordinate {i} of the {fold} fold (Model Exchange state), as the largest '
                   f'medial displacement of its basis vector.')
        for i in range(1, N + 1):
            yield (f'{fold}.qdot[{i}]', base + 1000 + i - 1, f'{fold}.q[{i}]', 'm/s',
                   f'Rate of reduced coordinate {i} of the {fold} fold (a state, and der({fold}.q[{i}])).')
        for i in range(1, N + 1):
            yield (f'der({fold}.qdot[{i}])', base + 2000 + i - 1, f'{fold}.qdot[{i}]', 'm/s2',
                   f'Acceleration of reduced coordinate {i} of the {fold} fold.')


def block(first_index):
    names = {}
    lines = [f'    {BEGIN}']
    for k, (name, vr, der, unit, desc) in enumerate(variables()):
        names[name] = first_index + k
        attr = f' derivative="{names[der]}"' if der else ''
        lines.append(f'    <ScalarVariable name="{name}" valueReference="{vr}" causality="local" '
                     f'variability="continuous" initial="calculated" description="{desc}">'
                     f'<Real unit="{unit}"{attr}/></ScalarVariable>')
    lines.append(f'    {END}')
    derivs = [names[n] for n, _, der, _, _ in variables() if der]
    return '\n'.join(lines) + '\n', derivs


def render(xml):
    # The block moves to the end of the variables.
    xml = re.sub(r'\n    ' + re.escape(BEGIN) + r'.*?' + re.escape(END) + r'\n', '\n', xml, flags=re.S)
    head, tail = xml.split('  </ModelVariables>', 1)
    count = len(re.findall(r'<ScalarVariable ', head))
    text, derivs = block(count + 1)
    xml = head + text + '  </ModelVariables>' + tail
    # <Derivatives> after <Outputs>, and the states and derivatives among the InitialUnknowns.
    xml = re.sub(r'\n    <Derivatives>.*?</Derivatives>', '', xml, flags=re.S)
    der_xml = '\n    <Derivatives>\n' + ''.join(f'      <Unknown index="{d}"/>\n' for d in derivs) + '    </Derivatives>'
    xml = xml.replace('    </Outputs>', '    </Outputs>' + der_xml, 1)
    states = list(range(count + 1, count + 1 + 6 * N))
    init = re.search(r'<InitialUnknowns>(.*?)</InitialUnknowns>', xml, flags=re.S)
    # The other initial unknowns: every output and calculated parameter (FMI 2.0,
    # 2.2.8), by their indices now (variables added before the block shift them).
    tags = re.findall(r'<ScalarVariable [^>]*>', head)
    kept = [k + 1 for k, t in enumerate(tags) if re.search(r'causality="(output|calculatedParameter)"', t)]
    body = ''.join(f'      <Unknown index="{i}"/>\n' for i in sorted(set(kept) | set(states)))
    xml = xml[:init.start(1)] + '\n' + body + '    ' + xml[init.end(1):]
    return xml


if __name__ == '__main__':
    xml = open(XML, encoding='utf-8').read()
    new = render(xml)
    if '--check' in sys.argv:
        sys.exit(0 if new == xml else 'modelDescription.xml: the me-states block is stale; run me_states.py')
    open(XML, 'w', encoding='utf-8').write(new)
