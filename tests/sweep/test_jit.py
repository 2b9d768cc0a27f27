"""The numba meter counts real compilations and loads from the disk cache."""

from __future__ import annotations

from peelcont.sweep.jit import JitMeter


def test_a_new_function_counts_as_one_compilation_and_a_second_call_as_none():
    import numba

    @numba.njit
    def twice(x):
        return 2 * x

    meter = JitMeter().start()
    assert twice(3) == 6
    first = meter.stop()
    assert first["jit_compiles"] == 1 and first["jit_compile_time"] > 0
    meter = JitMeter().start()
    assert twice(4) == 8
    assert meter.stop() == {"jit_compiles": 0, "jit_compile_time": 0.0,
                            "jit_cache_loads": 0}
