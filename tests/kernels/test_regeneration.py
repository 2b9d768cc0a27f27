"""The committed kernels are exactly what symbolic/ generates (docs/theory.md §7)."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

import symbolic.__main__ as gen_main

REPO = Path(__file__).resolve().parents[2]


def test_check_passes_on_committed_kernels():
    proc = subprocess.run([sys.executable, "-m", "symbolic", "--check"], cwd=REPO,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]


def test_check_fails_with_a_diff_on_an_edited_kernel(tmp_path, monkeypatch, capsys):
    for path in (REPO / "peelcont" / "_generated").glob("*.py"):
        (tmp_path / path.name).write_text(path.read_text())
    edited = tmp_path / "beam.py"
    edited.write_text(edited.read_text().replace("x0 = ", "x0 = 1.0 + ", 1))
    monkeypatch.setattr(gen_main, "GENERATED", tmp_path)
    assert gen_main.check() == 1
    out = capsys.readouterr().out
    assert "--- committed/beam.py" in out and "+++ regenerated/beam.py" in out


def test_headers_name_source_and_hash():
    from symbolic.codegen import source_hash
    for name, (_, deps) in gen_main.MODULES.items():
        head = (REPO / "peelcont" / "_generated" / f"{name}.py").read_text().splitlines()[:6]
        assert "DO NOT EDIT" in head[0] and f"symbolic/{name}.py" in head[0]
        for d in deps:
            digest = source_hash(REPO / "symbolic" / f"{d}.py")
            assert any(digest in line for line in head), (name, d)


def test_import_compiles_nothing():
    """Importing the package and its kernels compiles no kernel (numba is lazy)."""
    code = (
        "import peelcont, peelcont.cli\n"
        "from peelcont._generated import adhesion, beam, lennard_jones\n"
        "mods = (adhesion, beam, lennard_jones)\n"
        "n = sum(len(getattr(m, k).signatures) for m in mods for k in m.__all__)\n"
        "print(n)\n"
    )
    env = dict(os.environ, NUMBA_DISABLE_JIT="0")
    proc = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True,
                          text=True, env=env, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "0"


# with -m slow: the committed check above already regenerates under the environment's
# hash seed (random unless PYTHONHASHSEED is set) and compares byte for byte
@pytest.mark.slow
@pytest.mark.parametrize("seed", ["0", "12345"])
def test_generation_is_deterministic(tmp_path, seed):
    proc = subprocess.run([sys.executable, "-m", "symbolic", "--out", str(tmp_path)], cwd=REPO,
                          capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, PYTHONHASHSEED=seed))
    assert proc.returncode == 0, proc.stderr
    for path in tmp_path.glob("*.py"):
        assert path.read_text() == (REPO / "peelcont" / "_generated" / path.name).read_text()


def test_inverse_powers_share_one_reciprocal():
    """Negative powers of a symbol are printed as products of one reciprocal (one
    division per base), and the printed body evaluates to the expression."""
    import math

    import sympy as sp

    from symbolic.codegen import _body

    r, a = sp.symbols("r a", positive=True)
    exprs = [a / r**3 - 2 / r**9 + 1 / (r + a) ** 2, 5 * r**-10]
    lines = _body(exprs, "    ", (), (), "x")
    body = "\n".join(lines)
    assert body.count("1.0/") == 2  # 1/r, and 1/(r + a) of the CSE symbol of r + a
    namespace = {"math": math, "r": 1.3, "a": 0.7}
    code = "def f():\n" + body + "\n"
    exec(code, namespace)  # noqa: S102 - generated test code
    got = namespace["f"]()
    want = [float(e.subs({r: 1.3, a: 0.7})) for e in exprs]
    assert got == pytest.approx(tuple(want), rel=1e-14)
