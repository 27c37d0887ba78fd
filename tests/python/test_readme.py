"""README.md's variable table stays true to modelDescription.xml."""
import os

from fmpy import read_model_description

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


def test_readme_lists_every_variable_with_its_unit_and_start(fmu_path):
    readme = open(os.path.join(ROOT, 'README.md'), encoding='utf-8').read()
    rows = {line.split('|')[1].strip().strip('`'): line for line in readme.splitlines()
            if line.startswith('| `')}
    md = read_model_description(fmu_path)
    for v in md.modelVariables:
        assert v.name in rows, v.name
        cells = [c.strip() for c in rows[v.name].split('|')]
        assert cells[2] == v.causality and cells[4] == (v.unit or ''), v.name
        assert cells[5] == ('' if v.start is None else str(v.start)), v.name
    assert set(rows) == {v.name for v in md.modelVariables}
