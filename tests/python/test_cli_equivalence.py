"""`vocalfold simulate` runs the same model without FMI: its CSV equals the FMU's output."""
import subprocess

import numpy as np


def test_cli_output_equals_the_fmu_output(cli_path, default_run, tmp_path):
    out = tmp_path / 'cli.csv'
    subprocess.run([cli_path, 'simulate', '--stop-time', '0.3', '--step', '1e-4', '--p-sub', '800',
                    '--out', str(out), '--quiet'], check=True)
    cli = np.genfromtxt(out, delimiter=',', names=True, deletechars='')
    assert len(cli) == len(default_run)
    for name in default_run.dtype.names:
        np.testing.assert_array_equal(cli[name], default_run[name].astype(np.float64), err_msg=name)


def test_the_cli_slow_start_is_the_fmu_driven_by_a_ramped_input(cli_path, fmu_path, tmp_path):
    """`--p-sub-ramp T` sets p_sub = P t/T at the start of each communication step, as
    FMPy does with a ramp input signal (interpolated at each communication point): the two
    runs agree to round-off of the time points."""
    import fmpy
    stop, ramp, p = 0.03, 0.01, 800.0
    out = tmp_path / 'ramp.csv'
    subprocess.run([cli_path, 'simulate', '--stop-time', str(stop), '--p-sub', str(p), '--p-sub-ramp', str(ramp),
                    '--out', str(out), '--quiet'], check=True)
    cli = np.genfromtxt(out, delimiter=',', names=True, deletechars='')
    signal = np.array([(0.0, 0.0), (ramp, p), (stop, p)], dtype=[('time', float), ('p_sub', float)])
    fmu = fmpy.simulate_fmu(fmu_path, stop_time=stop, output_interval=1e-4, input=signal)
    assert len(cli) == len(fmu)
    # p_sub as the folds saw it over each step: the ramp's value at the step's start.
    t = cli['time']
    np.testing.assert_allclose(cli['p_sub_glottis'][1:], p * np.minimum(t[:-1] / ramp, 1.0), rtol=1e-9, atol=1e-9)
    for name in ('Q', 'A_min', 'left.probe_uy', 'p_sub_glottis'):
        scale = np.max(np.abs(fmu[name]))
        np.testing.assert_allclose(cli[name], fmu[name], rtol=0, atol=1e-7 * scale, err_msg=name)


def run_cli(cli_path, out, settings, stop, *extra):
    """`vocalfold simulate` of `stop` seconds with NAME=VALUE `settings`, to `out`."""
    args = [cli_path, 'simulate', '--stop-time', str(stop), '--out', str(out), '--quiet', *extra]
    for s in settings:
        args += ['--set', s]
    subprocess.run(args, check=True)


def slice_run(cli_path, tmp_path, tag, settings=(), stop=0.03):
    out, sl = tmp_path / f'{tag}.csv', tmp_path / f'{tag}_slices.csv'
    run_cli(cli_path, out, settings, stop, '--slices-out', str(sl))
    d = np.genfromtxt(out, delimiter=',', names=True, deletechars='')
    e = np.genfromtxt(sl, delimiter=',', names=True, deletechars='')
    n = int(e['slice'].max()) + 1
    return d, e, n


def test_the_slices_csv_adds_up_to_the_outputs(cli_path, tmp_path):
    """`--slices-out`: at every output time the slices' flows sum to Q, their open gaps
    weighted by width to A_min, their smallest gap is gap_min, `closed` is every slice
    closed, `closed_fraction` the closed slices' share of the width, a slice is closed
    exactly where its gap reaches zero, the widths span the fold (L0 (1 + elongation); in
    3D less the half spacings at the fixed end planes); and the outputs are the same to
    the bit as without it.
    The 2D default (mirrored slices), a 2D polyp (unmerged slices) and a short 3D run."""
    cases = [('default', ()), ('polyp', ('left.polyp=true', 'left.polyp.B=0.001', 'left.polyp.C=0.001')),
             ('dim3', ('model_dim=3',))]
    for tag, settings in cases:
        stop = 0.002 if tag == 'dim3' else 0.03
        d, e, n = slice_run(cli_path, tmp_path, tag, settings, stop)
        assert len(e) == n * len(d), tag
        np.testing.assert_array_equal(e['time'].reshape(-1, n)[:, 0], d['time'])
        q, h = e['q'].reshape(-1, n), e['h_min'].reshape(-1, n)
        w, closed = e['width'][:n], e['closed'].reshape(-1, n)
        np.testing.assert_allclose(q.sum(axis=1), d['Q'], rtol=1e-12, atol=1e-18, err_msg=tag)
        np.testing.assert_allclose((w * np.maximum(h, 0)).sum(axis=1), d['A_min'], rtol=1e-12, atol=1e-20,
                                   err_msg=tag)
        np.testing.assert_array_equal(h.min(axis=1), d['gap_min'], err_msg=tag)
        np.testing.assert_array_equal(np.all(closed == 1, axis=1).astype(float), d['closed'], err_msg=tag)
        np.testing.assert_array_equal(closed == 1, h <= 0, err_msg=tag)
        # The `closed_fraction` output: the closed slices' share of the width, 1 exactly when `closed`.
        np.testing.assert_allclose(d['closed_fraction'], (w * (closed == 1)).sum(axis=1) / w.sum(), rtol=1e-12,
                                   atol=1e-15, err_msg=tag)
        np.testing.assert_array_equal(d['closed_fraction'] == 1, d['closed'] == 1, err_msg=tag)
        cf = d['closed_fraction']
        assert not np.any(np.signbit(cf)), tag  # no −0 written
        if tag != 'dim3':  # (the 3D run is 2 ms: closed at rest, then open)
            assert np.any((cf > 0) & (cf < 1)), (tag, 'the runs close part of the glottis')
        assert np.all(q[closed == 1] == 0), tag
        length = 0.016 * (1 - 0.04)
        if tag == 'dim3':
            # The node planes between the fixed end planes, each half-way to its neighbours.
            dz = np.diff(e['z'][:n])
            assert np.all(e['z'][:n] > 0) and np.all(e['z'][:n] < length) and np.all(dz > 0)
            # Σ (z_{i+1} − z_{i−1})/2 with z_0 = 0 and z_{n+1} = L.
            np.testing.assert_allclose(w.sum(), 0.5 * (length + e['z'][n - 1] - e['z'][0]), rtol=1e-12)
        else:
            assert abs(w.sum() - length) < 1e-12, (tag, w.sum())
        if tag != 'dim3':
            # The diagnostic does not perturb the run.
            plain = tmp_path / f'{tag}_plain.csv'
            run_cli(cli_path, plain, settings, stop)
            assert plain.read_bytes() == (tmp_path / f'{tag}.csv').read_bytes(), tag
    # Mirrored slices stand for z and L − z (the lower z given); a 2D polyp's are each their own.
    _, e, n = slice_run(cli_path, tmp_path, 'default', stop=1e-4)
    assert n == 8 and e['z'][:n].max() < 0.5 * 0.01536
    _, e, n = slice_run(cli_path, tmp_path, 'polyp', ('left.polyp=true', 'left.polyp.B=0.001',
                                                       'left.polyp.C=0.001'), stop=1e-4)
    assert n == 16 and e['z'][:n].max() > 0.5 * 0.01536
