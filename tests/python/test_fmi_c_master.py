"""A C master (tests/bench/fmi_loop.c, compiled here with the C compiler the Rust build
links with) drives VocalFold.fmu through the FMI 2.0 C interface: dlopen, fmi2Instantiate
with its own callbacks, start values, and at every 1/44,100 s step fmi2SetReal(p_sub),
fmi2DoStep and fmi2GetReal of every Real output. The flow it reads is FMPy's to the bit: a
second host, written against the standard's C API and not through ctypes, sees the same
model (bench_fmi.py times the same loops)."""
import pytest

import bench_fmi

STEPS = 0.01  # s: 441 communication steps


@pytest.mark.parametrize('settings', [{}, {'reduction': '1'}], ids=['full order', 'reduced'])
def test_a_c_master_reads_the_flow_fmpy_reads_to_the_bit(fmu_path, tmp_path, settings):
    harness = bench_fmi.build_harness(str(tmp_path))
    unpacked, guid, binary, resources = bench_fmi.unpack(tmp_path)
    var = bench_fmi.variables(unpacked[1])
    c = bench_fmi.c_loop(harness, binary, guid, resources, var, settings, STEPS, None, warmup=0.0)
    _, fmpy_sum = bench_fmi.fmpy_loop(unpacked, var, settings, STEPS, None, warmup=0.0)
    assert c['steps_timed'] == round(STEPS / bench_fmi.STEP)
    assert c['outputs_read'] == len(bench_fmi.real_outputs(var)) >= 14
    # Σ Q over the steps, the glottis open for most of them: a real flow, summed in the
    # same order by both hosts.
    assert fmpy_sum > 1e-4
    assert c['checksum'] == fmpy_sum, (c['checksum'], fmpy_sum)
