"""Print sympy expressions as numba kernels (docs/theory.md §7).

Each :class:`Kernel` becomes one ``@njit(cache=True)`` function on plain floats (and,
for array outputs, preallocated 1-D float arrays). Common subexpressions are eliminated
with :func:`sympy.cse` before printing; integer powers are printed as products (numba
would otherwise call ``pow``), constants as exact-rounded float literals.

``error_model="numpy"`` makes a division by zero give inf/nan instead of raising, so
that the caller can test ``isfinite`` on a kernel's output in a hot loop; no kernel
divides by zero in its domain (the thick-film kernel at cos θ = 0 is outside it).
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
from sympy.printing.pycode import PythonCodePrinter

REPO = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Kernel:
    """One generated function.

    Parameters
    ----------
    name : str
        Function name in the generated module.
    args : tuple of sympy.Symbol
        Scalar arguments, in order.
    outputs : list of sympy.Expr
        Output expressions (the ``else`` branch when ``piecewise`` is given).
    out_arrays : tuple of str
        If empty the function returns its outputs (a float, or a tuple of floats).
        Otherwise the outputs are written into these 1-D arrays, appended to the
        arguments; ``split`` gives the output indices where the next array starts.
    piecewise : (str, list of sympy.Expr) or None
        A condition in the kernel's argument names and the outputs used where it holds.
    doc : str
        First line of the docstring.
    rows : tuple of (str, int)
        Non-empty: a *block* kernel ``name(wk, m, <other args>)`` that loops over the
        columns j < m of the 2-D array ``wk``, reads each named argument from its row
        and writes the outputs into rows ``out_row``, ``out_row + 1``, …: one loop with
        no call and no branch, which the compiler vectorizes.
    out_row : int
        First output row of a block kernel.
    """

    name: str
    args: tuple
    outputs: list
    out_arrays: tuple = ()
    split: tuple = ()
    piecewise: tuple | None = None
    doc: str = ""
    rows: tuple = ()
    out_row: int = 0
    _unused: dict = field(default_factory=dict, compare=False, repr=False)


class NumbaPrinter(PythonCodePrinter):
    """Python printer with integer powers unrolled and rationals as float literals."""

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.as_base_exp()
        if exp.is_Integer:
            n = int(exp)
            b = self.parenthesize(base, 100)
            if n == 0:
                return "1.0"
            prod = "*".join([b] * abs(n))
            if n > 0:
                return prod if n == 1 else f"({prod})"
            return f"(1.0/({prod}))"
        if exp == sp.Rational(1, 2):
            return f"math.sqrt({self._print(base)})"
        if exp == -sp.Rational(1, 2):
            return f"(1.0/math.sqrt({self._print(base)}))"
        return super()._print_Pow(expr, rational=rational)

    def _print_Rational(self, expr):
        return repr(float(expr))

    def _print_Integer(self, expr):
        return f"{int(expr)}.0"

    def _print_Float(self, expr):
        return repr(float(expr))


_PRINTER = NumbaPrinter({"standard": "python3", "fully_qualified_modules": True})


def _print(expr) -> str:
    return _PRINTER.doprint(expr)


def _reciprocals(replacements, reduced, prefix: str):
    """Replace every negative integer power b^−n of a symbol b (an argument or a CSE
    symbol) by r^n with r = 1/b defined once, right after b (arguments: first).

    The Lennard-Jones kernels take many inverse powers of the same gaps (1/r³, 1/r⁹,
    1/r¹⁰, …); printed as 1/(r·r·…) each is a division, the slowest arithmetic
    operation by far, while one reciprocal and products cost one division per gap.
    Returns the new (replacements, reduced).
    """
    def negative_powers(exprs):
        found = set()
        for e in exprs:
            for node in sp.preorder_traversal(e):
                if (node.is_Pow and node.base.is_Symbol and node.exp.is_Integer
                        and node.exp < 0):
                    found.add(node.base)
        return found

    bases = negative_powers([e for _, e in replacements] + list(reduced))
    if not bases:
        return replacements, reduced
    names = sp.numbered_symbols(prefix + "r")
    recip = {b: next(names) for b in sorted(bases, key=str)}

    def swap(e):
        return e.replace(lambda x: x.is_Pow and x.base in recip and x.exp.is_Integer
                         and x.exp < 0, lambda x: recip[x.base] ** (-x.exp))

    defined = {s for s, _ in replacements}
    out = [(recip[b], 1 / b) for b in recip if b not in defined]
    for s, e in replacements:
        out.append((s, swap(e)))
        if s in recip:
            out.append((recip[s], 1 / s))
    return out, [swap(e) for e in reduced]


def _cse_lines(outputs, indent: str, prefix: str):
    """CSE, reciprocals (:func:`_reciprocals`) and print; returns (assignment lines,
    printed outputs)."""
    syms = sp.numbered_symbols(prefix)
    replacements, reduced = sp.cse([sp.sympify(e) for e in outputs], symbols=syms)
    replacements, reduced = _reciprocals(replacements, reduced, prefix)
    lines = [f"{indent}{s} = {_print(e)}" for s, e in replacements]
    return lines, [_print(e) for e in reduced]


def _body(outputs, indent: str, out_arrays, split, prefix: str):
    """:func:`_cse_lines` and the outputs returned or written to ``out_arrays``."""
    lines, printed = _cse_lines(outputs, indent, prefix)
    if out_arrays:
        bounds = (0,) + tuple(split) + (len(printed),)
        for arr, lo, hi in zip(out_arrays, bounds[:-1], bounds[1:]):
            lines += [f"{indent}{arr}[{i - lo}] = {printed[i]}" for i in range(lo, hi)]
        lines.append(f"{indent}return")
    elif len(printed) == 1:
        lines.append(f"{indent}return {printed[0]}")
    else:
        lines.append(f"{indent}return ({', '.join(printed)})")
    return lines


def render_block_kernel(k: Kernel) -> str:
    """A block kernel (see :class:`Kernel` ``rows``): the outputs of column j into rows
    ``out_row + i`` of ``wk``, for j < m."""
    per_point = {name for name, _ in k.rows}
    scalars = [str(a) for a in k.args if str(a) not in per_point]
    out = [
        "@njit(cache=True, error_model=\"numpy\")",
        f"def {k.name}({', '.join(['wk', 'm'] + scalars)}):",
        f'    """{k.doc}"""',
        "    for j in range(m):",
    ]
    out += [f"        {name} = wk[{row}, j]" for name, row in k.rows]
    lines, printed = _cse_lines(k.outputs, " " * 8, "x")
    out += lines
    out += [f"        wk[{k.out_row + i}, j] = {e}" for i, e in enumerate(printed)]
    return "\n".join(out) + "\n"


def render_kernel(k: Kernel) -> str:
    if k.rows:
        return render_block_kernel(k)
    argnames = [str(a) for a in k.args] + list(k.out_arrays)
    out = [
        "@njit(cache=True, error_model=\"numpy\")",
        f"def {k.name}({', '.join(argnames)}):",
        f'    """{k.doc}"""',
    ]
    if k.piecewise is not None:
        cond, branch_outputs = k.piecewise
        out.append(f"    if {cond}:")
        out += _body(branch_outputs, " " * 8, k.out_arrays, k.split, "s")
    out += _body(k.outputs, " " * 4, k.out_arrays, k.split, "x")
    return "\n".join(out) + "\n"


def source_hash(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def header(module_name: str, sources) -> list:
    """The generated-file header: what produced it, from which sources (with hashes)."""
    lines = [
        f"# GENERATED FILE — DO NOT EDIT. Produced by `python -m symbolic` from symbolic/{module_name}.py.",
    ]
    for src in sources:
        rel = src.relative_to(REPO).as_posix()
        lines.append(f"# source sha256 {rel}: {source_hash(src)}")
    lines += [
        f"# Edit symbolic/{module_name}.py and regenerate; `python -m symbolic --check` verifies.",
        f'"""Generated numba code of symbolic/{module_name}.py (see its docstring)."""',
        "",
    ]
    return lines


def render_module(module_name: str, kernels, sources) -> str:
    """Whole generated file: header, imports, kernels, ``__all__``."""
    lines = header(module_name, sources) + [
        "import math",
        "",
        "from numba import njit",
        "",
        "__all__ = [" + ", ".join(f'"{k.name}"' for k in kernels) + "]",
        "",
    ]
    text = "\n".join(lines)
    for k in kernels:
        text += "\n\n" + render_kernel(k)
    return text
