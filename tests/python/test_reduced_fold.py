"""The reduced fold through the FMU (Co-Simulation in FMPy) against the full-order run at
the same mesh and parameters, over the last 0.15 s of 0.3 s, at 800 Pa and at two other
pressures of the default fold's regular window (725-850 Pa: 700 Pa rests, 900 Pa is
irregular). The basis is the one README's table chose for results, Craig-Bampton with 160
modes (results/reduction/report-2.md, tests/python/reduction_study.py --reduction 2
--pressures 750 800 850); the tolerances are issue 9's."""
import fmpy
import pytest

from analysis import source_metrics

REDUCTION, N_MODES = 2, 160
PRESSURES = (750.0, 800.0, 850.0)
TOLERANCE = {'F0_Hz': 0.01, 'mean_flow_cm3_s': 0.02, 'ac_flow_cm3_s': 0.03, 'mfdr_L_s2': 0.05}


@pytest.fixture(scope='module')
def metrics(fmu_path, default_run):
    out = {}
    for p in PRESSURES:
        full = default_run if p == 800.0 else fmpy.simulate_fmu(
            fmu_path, stop_time=0.3, output_interval=1e-4, start_values={'p_sub': p})
        reduced = fmpy.simulate_fmu(fmu_path, stop_time=0.3, output_interval=1e-4,
                                    start_values={'p_sub': p, 'reduction': REDUCTION, 'n_modes': N_MODES})
        out[p] = source_metrics(full, 0.15), source_metrics(reduced, 0.15)
    return out


@pytest.mark.parametrize('p_sub', PRESSURES)
@pytest.mark.parametrize('measure', sorted(TOLERANCE))
def test_reduced_fold_matches_the_full_order_fold(measure, p_sub, metrics):
    full, reduced = metrics[p_sub]
    assert full['cycles'] >= 20 and reduced['cycles'] >= 20, 'both should phonate'
    err = reduced[measure] / full[measure] - 1.0
    assert abs(err) <= TOLERANCE[measure], f'{measure}: {reduced[measure]:.4g} vs {full[measure]:.4g} ({err:+.2%})'


@pytest.mark.parametrize('p_sub', PRESSURES)
def test_reduced_closed_quotient_matches(p_sub, metrics):
    full, reduced = metrics[p_sub]
    assert abs(reduced['closed_quotient'] - full['closed_quotient']) <= 0.03


def test_reduced_state_serializes_and_continues_bit_identically(fmu_path, tmp_path):
    import fmu_slaves
    unpacked = fmu_slaves.unpack('VocalFold', tmp_path)
    a, vr = fmu_slaves.slave(unpacked)
    a.setupExperiment(startTime=0.0)
    a.enterInitializationMode()
    a.setInteger([vr['reduction'], vr['n_modes']], [1, 20])
    a.setReal([vr['p_sub']], [800.0])
    a.exitInitializationMode()
    b, _ = fmu_slaves.started(unpacked)
    ref, got = fmu_slaves.continued_from_serialized(a, b, [vr['Q'], vr['right.probe_uy']], 20, 10)
    assert got == ref


def test_a_cached_basis_gives_the_same_run_through_the_fmu(fmu_path, tmp_path):
    # cache_dir: the first instance builds and stores the basis, the second loads it;
    # the flow is the same to the bit, and a corrupt file only costs a rebuild.
    start = {'p_sub': 800.0, 'reduction': 1, 'cache_dir': str(tmp_path / 'bases')}
    runs = [fmpy.simulate_fmu(fmu_path, stop_time=0.01, output_interval=1e-4, start_values=start)
            for _ in range(2)]
    files = list((tmp_path / 'bases').iterdir())
    assert len(files) == 1 and files[0].name.startswith('basis-')
    files[0].write_bytes(files[0].read_bytes()[:1000])
    messages = []
    runs.append(fmpy.simulate_fmu(fmu_path, stop_time=0.01, output_interval=1e-4, start_values=start,
                                  logger=lambda *args: messages.append(args[-1])))
    assert (runs[0]['Q'] == runs[1]['Q']).all() and (runs[0]['Q'] == runs[2]['Q']).all()
    assert any(b'ignored' in m for m in messages), messages
