"""The polyp studies' engine: the same study serially and on a Dask
LocalCluster of two workers gives identical tables; a worker killed mid-case
loses nothing (its case is rerun elsewhere); a finished case is not rerun.
The cases are real 3D modal runs on a coarse mesh, to keep the test short."""

import json
import os
import signal
import threading
import time
from pathlib import Path

import pytest

import study
import study_designs as designs

MM = 1e-3
COARSE = dict(mesh_size=8e-4, z_size=2.0e-3, polyp_intervals=6)
CASES = [designs.make(A=a, B=1.0 * MM, C=c) for a in (1.5 * MM, 2.5 * MM) for c in (0.5 * MM, 1.5 * MM)]


def run(tmp, **kw):
    rows, meta = study.run_study('l16', out=tmp, cases=CASES, analyse=False, quiet=True,
                                 **COARSE, **kw)
    return (Path(tmp) / 'table.csv').read_text(), meta


@pytest.fixture(scope='module')
def serial_table(tmp_path_factory):
    table, meta = run(tmp_path_factory.mktemp('serial'), serial=True)
    assert meta['cases'] == len(CASES) + 2  # two footprints: two healthy references
    return table


def test_two_dask_workers_give_the_serial_table(serial_table, tmp_path):
    table, meta = run(tmp_path, workers=2)
    assert table == serial_table
    pids = {json.loads(p.read_text())['worker_pid'] for p in (tmp_path / 'cases').glob('*.json')}
    assert os.getpid() not in pids and len(pids) >= 1, "the cases ran on the workers"


def test_a_killed_worker_loses_only_its_case_and_that_one_is_rerun(serial_table, tmp_path):
    from dask.distributed import Client, LocalCluster
    cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                           dashboard_address=':0')
    client = Client(cluster)
    killed = {}

    def kill_a_busy_worker():
        deadline = time.time() + 60
        while time.time() < deadline:
            busy = {w: keys for w, keys in client.processing().items() if keys}
            if busy:
                worker, keys = next(iter(busy.items()))
                pid = client.run(os.getpid, workers=[worker])[worker]
                os.kill(pid, signal.SIGKILL)
                stored = {p.stem for p in (tmp_path / 'cases').glob('*.json')}
                killed.update(pid=pid, keys=list(keys), stored=stored)
                return
            time.sleep(0.02)

    t = threading.Thread(target=kill_a_busy_worker)
    t.start()
    try:
        table, _ = run(tmp_path, scheduler=cluster.scheduler_address)
    finally:
        t.join()
        client.close()
        cluster.close()
    assert killed, "no worker was busy to kill"
    assert table == serial_table, "nothing lost, nothing changed"
    ids = [c['id'] for c in designs.with_references(CASES)]
    rerun = 0
    for key in killed['keys']:
        case = next(i for i in ids if key.startswith(f'case-{i}-'))
        if case in killed['stored']:
            continue  # it had finished (and been stored) before the kill
        row = json.loads((tmp_path / 'cases' / f'{case}.json').read_text())
        assert row['worker_pid'] != killed['pid'], "the killed worker's case was rerun elsewhere"
        rerun += 1
    assert rerun >= 1, 'the killed worker was running a case'


def test_a_folder_of_another_mesh_is_refused(serial_table, tmp_path):
    run(tmp_path, serial=True)
    with pytest.raises(SystemExit, match='another mesh'):
        study.run_study('l16', out=tmp_path, cases=CASES, analyse=False, quiet=True, serial=True,
                        **{**COARSE, 'polyp_intervals': 8})


def test_finished_cases_are_not_rerun(serial_table, tmp_path):
    run(tmp_path, serial=True)
    stamps = {p.name: p.stat().st_mtime_ns for p in (tmp_path / 'cases').glob('*.json')}
    victim = sorted(stamps)[0]
    (tmp_path / 'cases' / victim).unlink()
    table, meta = run(tmp_path, serial=True)
    assert meta['run_now'] == 1
    assert table == serial_table
    for p in (tmp_path / 'cases').glob('*.json'):
        if p.name != victim:
            assert p.stat().st_mtime_ns == stamps[p.name]


def test_l16_is_orthogonal():
    # Every pair of columns holds each of the 16 level pairs exactly once.
    rows = designs.l16_array()
    for i in range(5):
        for j in range(i + 1, 5):
            assert len({(r[i], r[j]) for r in rows}) == 16


def test_cases_differing_only_in_alpha_run_as_one_sweep_with_the_direct_answers(tmp_path):
    # One `vocalfold modal --polyp-alphas` task for the three stiffnesses, the
    # healthy reference on its own; each row against a direct run of its case.
    cases = [designs.make(A=1.5 * MM, B=1.0 * MM, C=1.5 * MM, alpha=a) for a in (2.0, 3.0, 5.0)]
    grouped = study.tasks(designs.with_references(cases))
    assert sorted(len(t) for t in grouped) == [1, 3]
    assert [c['alpha'] for c in max(grouped, key=len)] == [3.0, 2.0, 5.0]  # middle first
    rows, meta = study.run_study('mass-stiffness', out=tmp_path, cases=cases, analyse=False,
                                 quiet=True, serial=True, **COARSE)
    assert meta['run_now'] == 4
    mesh = {'exe': str(study.EXE), **COARSE}
    by_id = {r['id']: r for r in rows}
    for c in cases:
        direct = study.run_modal(c, mesh)
        for i in range(1, 5):
            f_sweep, f_direct = by_id[c['id']][f'f{i}_hz'], direct[f'f{i}_hz']
            assert abs(f_sweep - f_direct) < 1e-9 * f_direct, (c['id'], i, f_sweep, f_direct)
    # The stiffness moves the frequencies by more than that agreement.
    f1 = [by_id[c['id']]['f1_hz'] for c in cases]
    assert max(f1) - min(f1) > 1e-6 * f1[0]


def test_settings_reach_every_co_simulation_and_a_folder_holds_one_set(tmp_path):
    # `study.py pitch-intensity --set NAME=VALUE`: the value goes to the CLI of every
    # case (the row records it, and it changes the answer), a case's own value wins,
    # and a folder computed with other settings is refused, as one of another mesh.
    case = next(c for c in designs.pitch_intensity() if c['pairing'] == 'healthy' and c['p_sub'] == 800.0)
    merged = study.with_settings([case, {**case, 'set': {'rest_gap': '0'}}], {'rest_gap': '3e-4'})
    assert merged[0]['set'] == {'rest_gap': '3e-4'} and merged[1]['set'] == {'rest_gap': '0'}
    with pytest.raises(SystemExit, match='co-simulation'):
        study.with_settings(CASES, {'rest_gap': '3e-4'})
    plain, _ = study.run_study('pitch-intensity', out=tmp_path / 'plain', cases=[case], analyse=False,
                               quiet=True, serial=True)
    apart, meta = study.run_study('pitch-intensity', out=tmp_path / 'apart', cases=[case], analyse=False,
                                  quiet=True, serial=True, settings={'rest_gap': '3e-4'})
    assert meta['settings'] == {'rest_gap': '3e-4'} and apart[0]['rest_gap'] == '3e-4'
    # Folds 0.3 mm apart at rest (the default overlaps by 0.12 mm) pass more air.
    assert apart[0]['mean_flow_cm3_s'] > 1.5 * plain[0]['mean_flow_cm3_s'] > 0
    with pytest.raises(SystemExit, match='other --set settings'):
        study.run_study('pitch-intensity', out=tmp_path / 'plain', cases=[case], analyse=False,
                        quiet=True, serial=True, settings={'rest_gap': '3e-4'})
