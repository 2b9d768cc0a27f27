"""Cost of the generated kernels: cold compile time and warm time per call.

Not a figure of the paper: the numbers behind the foundation's closing note (theory §7).
Each kernel is compiled in a fresh process with an empty numba cache (numba's own
start-up is paid before the clock starts, with an unrelated function), then called warm:
from Python (dispatch included) and from inside a jitted loop (what the assembly pays).

Run: ``python studies/kernel_timing.py [--quick]``; prints a table, writes
``studies/output/kernel_timing.json``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

from peelcont.io import atomic_write_text

OUTPUT = Path(__file__).resolve().parent / "output"

#: kernel → (module, arguments as source, number of trailing output arrays)
KERNELS = {
    "beam_reissner_energy_residual_tangent": ("beam", "0.667, 20.0, 6.94, 166.7, 0.01, 0.02, 0.1, 0.0, 0.05, 0.12", 3),
    "beam_rigid_energy_residual_tangent": ("beam", "0.667, 20.0, 166.7, 0.01, 0.02, 0.1, 0.0, 0.05, 0.12", 3),
    "beam_reissner_energy": ("beam", "0.667, 20.0, 6.94, 166.7, 0.01, 0.02, 0.1, 0.0, 0.05, 0.12", 0),
    "adhesion_full": ("adhesion", "5.3, 0.3, 0.1, 0.4, 10.0", 0),
    "adhesion_thick": ("adhesion", "5.3, 0.3, 0.1, 0.4, 10.0", 0),
    "adhesion_flat": ("adhesion", "5.3, 0.3, 0.1, 0.4, 10.0", 0),
    "adhesion_flat_thick": ("adhesion", "5.3, 0.3, 0.1, 0.4, 10.0", 0),
    "adhesion_full_energy": ("adhesion", "5.3, 0.3, 0.1, 0.4, 10.0", 0),
}

_PROBE = r'''
import json, sys, time
import numpy as np
from numba import njit
@njit
def _warm(x):
    return x + 1.0
_warm(1.0)
from peelcont._generated import {module} as m
f = m.{name}
outs = [np.empty(1), np.empty(6), np.empty(36)][3 - {n_out}:] if {n_out} else []
t0 = time.perf_counter()
f({args}, *outs)
cold = time.perf_counter() - t0
n = {calls}
t0 = time.perf_counter()
for _ in range(n):
    f({args}, *outs)
py = (time.perf_counter() - t0) / n
@njit
def loop(n, e, r, k):
    s = 0.0
    for i in range(n):
        v = f({args_shifted}, *({outs_src}))
        s += {accumulate}
    return s
loop(10, np.empty(1), np.empty(6), np.empty(36))
t0 = time.perf_counter()
loop(n, np.empty(1), np.empty(6), np.empty(36))
jit = (time.perf_counter() - t0) / n
print(json.dumps(dict(cold=cold, python=py, jitted=jit)))
'''


def probe(name: str, calls: int) -> dict:
    module, args, n_out = KERNELS[name]
    parts = args.split(", ")
    parts[0] = f"{parts[0]} + 1e-9 * i"  # defeat hoisting out of the loop
    parts[1] = f"{parts[1]} + 1e-9 * i"
    outs_src = {0: "", 2: "r, k", 3: "e, r, k"}[n_out]
    accumulate = ("e[0] + r[0] + k[0]" if n_out == 3 else "r[0] + k[0]" if n_out == 2
                  else "v[0]" if module == "adhesion" and not name.endswith("_energy")
                  else "v")
    code = _PROBE.format(module=module, name=name, n_out=n_out, args=args, calls=calls,
                         args_shifted=", ".join(parts), outs_src=outs_src + ("," if outs_src else ""),
                         accumulate=accumulate)
    if n_out:
        code = code.replace("v = f(", "f(")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             env=env, timeout=600)
    if out.returncode != 0:
        raise RuntimeError(out.stderr)
    return json.loads(out.stdout.strip().splitlines()[-1])


def run(quick: bool = False) -> dict:
    calls = 20_000 if quick else 200_000
    names = list(KERNELS)[:2] if quick else list(KERNELS)
    return {name: probe(name, calls) for name in names}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args(argv)
    res = run(args.quick)
    print(f"{'kernel':38s} {'cold compile [s]':>16s} {'warm, Python [µs]':>18s} {'warm, jitted [µs]':>18s}")
    for name, r in res.items():
        print(f"{name:38s} {r['cold']:16.2f} {r['python'] * 1e6:18.3f} {r['jitted'] * 1e6:18.3f}")
    OUTPUT.mkdir(exist_ok=True)
    atomic_write_text(OUTPUT / "kernel_timing.json", json.dumps(res, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
