"""README.md's variable table stays true to modelDescription.xml."""
import os

from fmpy import read_model_description

from variables_table import expand

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..', '..'))


def test_readme_lists_every_variable_with_its_unit_and_start(fmu_path):
    readme = open(os.path.join(ROOT, 'README.md'), encoding='utf-8').read()
    readme = readme.split('## Variables', 1)[1].split('\n## ', 1)[0]  # the variable table's section
    rows = {name: line for line in readme.splitlines() if line.startswith('| `')
            for name in expand(line.split('|')[1].strip().strip('`'))}
    md = read_model_description(fmu_path)
    for v in md.modelVariables:
        assert v.name in rows, v.name
        cells = [c.strip() for c in rows[v.name].split('|')]
        assert cells[2] == v.causality and cells[4] == (v.unit or ''), v.name
        assert cells[5] == ('' if v.start is None else str(v.start)), v.name
        assert cells[6] == ('' if v.min is None else str(v.min)), v.name
        assert cells[7] == ('' if v.max is None else str(v.max)), v.name
    assert set(rows) == {v.name for v in md.modelVariables}
