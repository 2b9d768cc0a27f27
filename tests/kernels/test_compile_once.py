"""Each jitted function compiles once per array layout it is called with, not once more
per literal argument: numba types a constant argument of one jitted function to another
(``f(x, 0)``, or a counter that starts at ``0`` before a loop) as a literal and compiles a
specialization of the callee, and of everything the callee calls, for it. Constants
passed between jitted functions are cast (``np.int64(0)``, ``np.bool_(True)``)."""

import ast
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
PACKAGE = REPO / "peelcont"


def _jitted(tree):
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef) and any(
                "jit" in ast.unparse(d) for d in node.decorator_list):
            yield node


def _literal(arg) -> bool:
    if isinstance(arg, ast.UnaryOp) and isinstance(arg.op, ast.USub):
        arg = arg.operand
    return isinstance(arg, ast.Constant) and isinstance(arg.value, int)  # (bool too)


def _literal_calls(sources):
    """(file, line, caller, callee) of every call from a jitted function to a jitted
    function with an int or bool constant among its arguments."""
    trees = {path: ast.parse(path.read_text(encoding="utf-8")) for path in sources}
    names = {fn.name for tree in trees.values() for fn in _jitted(tree)}
    found = []
    for path, tree in trees.items():
        for fn in _jitted(tree):
            for call in ast.walk(fn):
                if not isinstance(call, ast.Call):
                    continue
                f = call.func
                name = f.id if isinstance(f, ast.Name) else getattr(f, "attr", None)
                args = list(call.args) + [k.value for k in call.keywords]
                if name in names and any(_literal(a) for a in args):
                    found.append((path.name, call.lineno, fn.name, name))
    return found


def test_no_jitted_call_passes_a_literal_constant():
    assert _literal_calls(sorted(PACKAGE.rglob("*.py"))) == []


def test_the_scan_finds_a_literal_constant(tmp_path):
    src = tmp_path / "m.py"
    src.write_text("from numba import njit\n\n@njit\ndef f(a, b):\n    return a\n\n"
                   "@njit\ndef g(a):\n    return f(a, -1) + f(a, b=True) + f(a, a)\n")
    assert [c[1:] for c in _literal_calls([src])] == [(9, "g", "f"), (9, "g", "f")]


_TRACE = """
import json, sys
from numba.core.registry import CPUDispatcher
from peelcont.api import trace_scene
from peelcont.scene import load_scene
scene = load_scene("gecko", ["mesh.elements=60", "continuation.lambda_max=120.0",
                             'continuation.stop="lambda_max"',
                             "continuation.eigenvalues=3"])
branch = trace_scene(scene).branch
assert branch.success, branch.message
seen = {}
for name, module in list(sys.modules.items()):
    if name.startswith("peelcont"):
        for obj in vars(module).values():
            if isinstance(obj, CPUDispatcher):
                seen[obj.py_func.__module__ + "." + obj.py_func.__name__] = [
                    str(s) for s in obj.signatures]
print(json.dumps(seen))
"""


@pytest.mark.slow
def test_a_branch_with_eigenvalues_compiles_no_literal_specialization(tmp_path):
    # an empty numba cache, so that every function the branch calls is compiled here
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)}
    proc = subprocess.run([sys.executable, "-c", _TRACE], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    seen = json.loads(proc.stdout.strip().splitlines()[-1])
    # the whole call tree was compiled here, down to the functions called only from
    # jitted code (the Rayleigh–Ritz step, the LDLᵀ pivot pass, the adhesion block),
    # and the block iteration's one entry from both the warm and the general path
    for name in ("linalg.subspace._rayleigh_ritz", "linalg.ldlt._pivot_pass",
                 "_generated.adhesion.adhesion_full_block",
                 "linalg.subspace._block_iteration"):
        assert len(seen["peelcont." + name]) == 1, (name, seen["peelcont." + name])
    literal = {name: sigs for name, sigs in seen.items()
               if any("Literal" in s for s in sigs)}
    assert literal == {}
