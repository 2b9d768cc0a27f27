"""The floor of the performance benchmark (issue 6): flops of one Newton iteration / rate.

Issue 6 asks that one Newton iteration of the production solver come within 3× of the
*floor*: the time its arithmetic alone needs on one core of this machine, with no memory
traffic, no Python, no branching. This module gives the two factors.

**Operations of one iteration** (:func:`newton_iteration_flops`), by part:

- *beam*: one column of ``beam_reissner_block`` per element (its energy, residual and
  lower tangent) plus the scatter of its residual (6) and lower tangent (21 entries)
  into the band and the sum of its energy;
- *adhesion*: one column of ``adhesion_full_block`` per Gauss point on [0, L_c]
  (closed form: the series branch for sections near vertical is not taken on the
  stable branch) plus the interpolation of (r_M, θ), the weighted scatter of its
  gradient and Hessian and the weighted sum of its energy;
- *factorization*: banded LDLᵀ of the free tangent, n = 3 (elements + 1) − 2 unknowns,
  half-bandwidth kd = 5;
- *solves*: two banded solves with that factor (the bordered corrector solves for R and
  for ∂R/∂λ).

The kernels' operations are counted by parsing the generated source in
``peelcont/_generated/`` (what numba compiles, with integer powers already written as
products: ``sympy.count_ops`` on the CSE output would count ``x**9`` as one operation).
Expressions of constants only (``1.0/(math.pi)``) are not counted: LLVM folds them.
Two counts are kept: *as written*, and *distinct*, after value numbering (an operation
on the same operands is counted once, commutative operands in either order), which is
what LLVM's GVN leaves of a straight-line kernel; the distinct count is the floor's.
The assembly's own arithmetic is counted by hand from the loops of
:func:`peelcont.model.assembly.assemble` (:data:`BEAM_SCATTER`,
:data:`ADHESION_SCATTER`), the factorization and solves from the algorithm
(:func:`ldlt_operations`, :func:`solve_operations`).

A *flop* is one add, subtract, multiply, divide or square root; cos and sin are counted
as calls (``trig``) but not as flops, and ride along in the realistic rate instead.

**Rates** (:func:`measured_flop_rate`), single core, numba, best of several runs:

- *peak*: a loop of fused multiply-adds (``fastmath``) over a small in-cache array, eight
  independent chains per element so that the FMA pipes stay full, vectorised by LLVM.
  It is this core's SIMD arithmetic ceiling: no code can do its flops faster.
- *realistic*: a loop compiled like the production kernels (scalar, no fastmath,
  ``error_model="numpy"``) performing the same mix of add, multiply, divide and cos per
  flop as one Newton iteration, in four independent chains (the kernels' DAGs have that
  much instruction-level parallelism and more). Its rate is flops per second with the
  trig calls included in the time.

**Which is the floor.** The realistic one (:func:`floor_seconds` default). The peak rate
assumes every operation is a vectorised FMA; the iteration is a sequence of small scalar
kernels whose divisions (≈ 7 % of the flops) and cos/sin calls dominate their time, and
whose results are scattered element by element, which SIMD across elements cannot do
without restructuring the assembly. ``flops / peak`` is therefore a bound that no
implementation of these kernels approaches (it is reported to show how far below the
hardware ceiling the mix sits), while ``flops / realistic`` is what the operations
cost at the rate this core sustains on exactly this mix: the time an iteration would take
if it did nothing but its arithmetic.

Run from the repository root: ``python -m studies.benchmark_floor``.
"""

from __future__ import annotations

import ast
import functools
import inspect
import math
import textwrap
import time
from collections import Counter

import numpy as np
from numba import njit

#: Elements of the paper resolution (docs/theory.md §3).
ELEMENTS = 300
#: Adhesion Gauss points per element (docs/theory.md §5).
GAUSS_POINTS = 4
#: Half-bandwidth of the tangent (node-wise DOF ordering, two-node elements).
KD = 5
#: Prescribed DOFs of the displacement control, u_x(L) and u_y(L) (docs/theory.md §3).
PRESCRIBED = 2
#: Operation kinds that count as flops.
FLOP_KINDS = ("add", "mul", "div", "sqrt")
#: All operation kinds the counter distinguishes (neg, abs and compare are not flops).
KINDS = FLOP_KINDS + ("trig", "neg", "abs", "compare")

#: Beam scatter per element (assemble's first loop): ``R[o + a] += re[a]`` for 6 entries,
#: ``band[a − b, o + b] += ke[6a + b]`` for the 21 lower ones and Π_int += e (1).
BEAM_SCATTER = Counter(add=28)
#: Adhesion work per Gauss point outside the kernel (assemble's second loop):
#: n1 = 1 − ξ (1 add); r_M = y0 + n1 u + n2 u (2 mul, 2 add); θ = n1 θ1 + n2 θ2 (2 mul,
#: 1 add); lower-face gap r_M − 0.5 h |cos θ| (1 trig, 1 abs, 2 mul, 1 add, 2 compares
#: with 0 and the cutoff; its cos θ is counted although the kernel computes it again);
#: Π_c += w W (1 mul, 1 add); residual 4 × (w N_a W_a: 2 mul, 1 add); band 10 lower
#: entries × (w N_a N_b W_ab: 3 mul, 1 add).
ADHESION_SCATTER = Counter(add=1 + 2 + 1 + 1 + 1 + 4 + 10, mul=2 + 2 + 2 + 1 + 8 + 30,
                           trig=1, abs=1, compare=2)

#: Peak loop: array length (in L1), sweeps per timing, FMA steps per chain, chains.
PEAK_SIZE = 256
PEAK_SWEEPS = 4000
PEAK_STEPS = 16
PEAK_CHAINS = 8
#: Realistic loop: array length, sweeps per timing, flops per element (approximate),
#: independent chains.
MIX_SIZE = 256
MIX_SWEEPS = 400
MIX_FLOPS = 400
MIX_CHAINS = 4
#: Timings per rate; the best is kept (a floor wants the machine at its fastest).
REPEATS = 7


# --- counting the generated kernels -----------------------------------------------------


class _Counter:
    """Operation counts of straight-line kernel source, as written and distinct."""

    _BINOPS = {ast.Add: "add", ast.Sub: "add", ast.Mult: "mul", ast.Div: "div"}
    _CALLS = {"math.cos": "trig", "math.sin": "trig", "math.sqrt": "sqrt", "abs": "abs"}

    def __init__(self):
        self.env = {}
        self.seen = set()
        self.written = Counter()
        self.distinct = Counter()

    def _op(self, kind, key):
        self.written[kind] += 1
        if key not in self.seen:
            self.seen.add(key)
            self.distinct[kind] += 1
        return key

    def expr(self, node):
        """Value number of ``node``; a key starting with "const" is a folded constant."""
        if isinstance(node, ast.Constant):
            return ("const", node.value)
        if isinstance(node, ast.Name):
            return self.env.get(node.id, ("arg", node.id))
        if isinstance(node, ast.Attribute) and ast.unparse(node) == "math.pi":
            return ("const", "pi")
        if isinstance(node, ast.BinOp) and type(node.op) in self._BINOPS:
            a, b = self.expr(node.left), self.expr(node.right)
            name = type(node.op).__name__
            if isinstance(node.op, (ast.Add, ast.Mult)):
                a, b = sorted((a, b), key=repr)
            key = (name, a, b)
            if a[0] == "const" and b[0] == "const":
                return ("const", key)
            return self._op(self._BINOPS[type(node.op)], key)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            a = self.expr(node.operand)
            return ("const", ("neg", a)) if a[0] == "const" else self._op("neg", ("neg", a))
        if isinstance(node, ast.Call) and ast.unparse(node.func) in self._CALLS:
            name = ast.unparse(node.func)
            args = tuple(self.expr(x) for x in node.args)
            return self._op(self._CALLS[name], (name,) + args)
        if isinstance(node, ast.Compare):
            keys = [self.expr(node.left)] + [self.expr(x) for x in node.comparators]
            return self._op("compare", ("cmp",) + tuple(keys))
        if isinstance(node, ast.Tuple):
            return ("tuple",) + tuple(self.expr(x) for x in node.elts)
        if isinstance(node, ast.Subscript):  # an input read from a block kernel's rows
            return ("arg", ast.unparse(node))
        raise ValueError(f"unexpected syntax in a kernel: {ast.unparse(node)}")

    def block(self, statements, take_if: bool):
        for st in statements:
            if isinstance(st, ast.Expr) and isinstance(st.value, ast.Constant):
                continue  # docstring
            if isinstance(st, ast.Assign):
                key = self.expr(st.value)
                for target in st.targets:
                    if isinstance(target, ast.Name):
                        self.env[target.id] = key
            elif isinstance(st, ast.Return):
                if st.value is not None:
                    self.expr(st.value)
                return True
            elif isinstance(st, ast.If):
                self.expr(st.test)
                if take_if and self.block(st.body, take_if):
                    return True
            elif isinstance(st, ast.For):  # a block kernel: one column, one point's work
                if self.block(st.body, take_if):
                    return True
            else:
                raise ValueError(f"unexpected statement in a kernel: {ast.unparse(st)}")
        return False


def kernel_operations(kernel, take_if: bool = False) -> dict:
    """Operations of one call of a generated kernel.

    Parameters
    ----------
    kernel : numba dispatcher
        A function of ``peelcont._generated`` (straight-line code, optionally one
        leading ``if`` whose body returns).
    take_if : bool
        Count the ``if`` body (the adhesion's series branch) instead of the code after it.

    Returns
    -------
    dict
        ``{"written": Counter, "distinct": Counter}`` over :data:`KINDS`.
    """
    src = textwrap.dedent(inspect.getsource(kernel.py_func))
    fn = ast.parse(src).body[0]
    c = _Counter()
    c.block(fn.body, take_if)
    return {"written": c.written, "distinct": c.distinct}


def ldlt_operations(n: int, kd: int = KD) -> Counter:
    """Operations of a banded LDLᵀ factorization without pivoting.

    Column j (m = min(kd, n − 1 − j) entries below the pivot d_j) needs m divisions
    ``l_i = a_ij / d_j`` and the update of the trailing m × m lower triangle
    ``a_rp −= l_r a_pj`` (1 ≤ p ≤ r ≤ m; a_pj = d_j l_p is still in storage):
    m (m + 1) / 2 multiply-subtracts. Summed over the columns, ≈ n kd (kd + 2) flops
    (35 n at kd = 5; the rule of thumb n kd (kd + 3) also counts a reciprocal per entry).
    This is the algorithm's minimum; an implementation that also watches the element
    growth ``|w_p l_p|`` and divides the column once more in place does 2 m more per
    column (45 n at kd = 5).
    """
    m = np.minimum(kd, n - 1 - np.arange(n))
    upd = int((m * (m + 1) // 2).sum())
    return Counter(div=int(m.sum()), mul=upd, add=upd)


def solve_operations(n: int, kd: int = KD, rhs: int = 2) -> Counter:
    """Operations of ``rhs`` solves with a banded LDLᵀ factor.

    Per right-hand side: forward substitution with L and back substitution with Lᵀ,
    one multiply-subtract per sub-diagonal entry each (2 Σ m_j), and n divisions by the
    pivots: ≈ n (4 kd + 1) flops.
    """
    m = int(np.minimum(kd, n - 1 - np.arange(n)).sum())
    return Counter(mul=2 * m * rhs, add=2 * m * rhs, div=n * rhs)


def flops(ops: Counter) -> int:
    """Sum of the flop kinds (:data:`FLOP_KINDS`) of an operation count."""
    return int(sum(ops.get(k, 0) for k in FLOP_KINDS))


def _scale(ops: Counter, k: int) -> Counter:
    return Counter({name: k * v for name, v in ops.items()})


def adhesion_points(elements: int, gauss_points: int = GAUSS_POINTS,
                    length: float = 200.0, adhesive_length: float = 150.0) -> int:
    """Adhesion quadrature points of the production mesh (elements with a part in [0, L_c])."""
    from peelcont.model.mesh import Mesh

    return int(Mesh.uniform(length, elements, adhesive_length, gauss_points).gauss_xi.size)


def newton_iteration_flops(elements: int = ELEMENTS, gauss_points: int = GAUSS_POINTS) -> dict:
    """Flops of one Newton iteration of the production solver, by part (gecko scene).

    Parameters
    ----------
    elements : int
        Mesh resolution.
    gauss_points : int
        Adhesion quadrature points per element.

    Returns
    -------
    dict
        ``beam``, ``adhesion``, ``assembly`` (their sum), ``factorization``, ``solves``
        and ``total``: flops (distinct count, see the module docstring);
        ``operations``: per part, the Counter of every operation kind (trig calls,
        divisions, …); ``kernels``: per generated kernel, its written and distinct
        counts; ``n``: unknowns; ``points``: adhesion quadrature points.
    """
    from peelcont._generated import adhesion as gen_adh
    from peelcont._generated import beam as gen_beam

    beam_k = kernel_operations(gen_beam.beam_reissner_block)
    adh_k = kernel_operations(gen_adh.adhesion_full_block)
    points = adhesion_points(elements, gauss_points)
    n = 3 * (elements + 1) - PRESCRIBED
    ops = {
        "beam": _scale(beam_k["distinct"] + BEAM_SCATTER, elements),
        "adhesion": _scale(adh_k["distinct"] + ADHESION_SCATTER, points),
        "factorization": ldlt_operations(n),
        "solves": solve_operations(n),
    }
    ops["assembly"] = ops["beam"] + ops["adhesion"]
    ops["total"] = ops["assembly"] + ops["factorization"] + ops["solves"]
    out = {part: flops(c) for part, c in ops.items()}
    out.update(operations=ops, n=n, points=points,
               kernels={"beam_reissner_block": beam_k, "adhesion_full_block": adh_k})
    return out


# --- measured rates -----------------------------------------------------------------------


def _peak_source(steps: int, chains: int) -> tuple[str, int]:
    """Source of the FMA loop and its flops per element."""
    ys = [f"y{k}" for k in range(chains)]
    lines = ["def peak(a, sweeps):", "    n = a.size", "    for s in range(sweeps):",
             "        for i in range(n):", "            x = a[i]"]
    lines += [f"            {y} = x + {k}.0" for k, y in enumerate(ys)]
    for _ in range(steps):
        lines += [f"            {y} = {y} * 0.999 + 0.001" for y in ys]
    lines.append(f"            a[i] = {' + '.join(ys)} - {float(chains - 1)}")
    per_element = 2 * steps * chains + (chains - 1) + chains
    return "\n".join(lines), per_element


def _mix_source(mix: dict, total: int, chains: int) -> tuple[str, int, Counter]:
    """Source of the realistic loop: ``total`` flops per element in the proportions of
    ``mix`` (add, mul, div, sqrt, trig per flop), spread evenly over ``chains`` chains."""
    counts = {k: int(round(total * mix.get(k, 0.0))) for k in ("add", "mul", "div", "sqrt", "trig")}
    if mix.get("trig", 0) > 0:
        counts["trig"] = max(counts["trig"], 1)
    seq = []
    for kind, c in counts.items():
        seq += [((j + 0.5) / c, kind) for j in range(c)]
    seq = [kind for _, kind in sorted(seq)]
    # chain c takes every chains-th operation, its list rotated by c/chains of its
    # length, so that the chains rarely do the same operation in step: the superword
    # (SLP) vectorizer finds little to pack, as in the irregular DAGs of the kernels
    step = {"add": "{v} = {v} + x", "mul": "{v} = {v} * 0.97", "div": "{v} = {v} / d",
            "sqrt": "{v} = math.sqrt(abs({v}) + 1.0)", "trig": "{v} = math.cos({v})"}
    vs = [f"v{k}" for k in range(chains)]
    # the elements are summed into one float: without fastmath that reduction cannot
    # be reordered, so the loop over elements is not vectorised either (the kernels are
    # called once per element and scatter their results; nothing vectorises them)
    lines = ["def mix(a, sweeps):", "    n = a.size", "    total = 0.0",
             "    for s in range(sweeps):", "        for i in range(n):",
             "            x = a[i]", "            d = 1.0 + x"]
    lines += [f"            {v} = x + {float(c)}" for c, v in enumerate(vs)]  # distinct starts
    subs = [seq[c::chains] for c in range(chains)]
    subs = [sub[len(sub) * c // chains:] + sub[:len(sub) * c // chains]
            for c, sub in enumerate(subs)]
    for j in range(max(len(sub) for sub in subs)):
        for v, sub in zip(vs, subs):
            if j < len(sub):
                lines.append("            " + step[sub[j]].format(v=v))
    lines.append(f"            total += {' + '.join(vs)}")
    lines.append("    return total")
    done = Counter(counts)
    done["add"] += 1 + 2 * chains             # d = 1 + x, the starts, the sum into total
    if done["sqrt"]:
        done["add"] += done["sqrt"]           # the + 1.0 inside each sqrt
        done["abs"] += done["sqrt"]
    return "\n".join(lines), flops(done), done


def _compile(src: str, name: str, **options):
    scope = {"math": math}
    exec(compile(src, f"<benchmark_floor {name}>", "exec"), scope)
    return njit(**options)(scope[name])


def _best_time(fn, args, repeats: int) -> float:
    fn(*args)  # compile and warm
    best = math.inf
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn(*args)
        best = min(best, time.perf_counter() - t0)
    return best


def iteration_mix(elements: int = ELEMENTS) -> dict:
    """Operation kinds per flop of one Newton iteration (add, mul, div, sqrt, trig)."""
    ops = newton_iteration_flops(elements)["operations"]["total"]
    f = flops(ops)
    return {k: ops.get(k, 0) / f for k in ("add", "mul", "div", "sqrt", "trig")}


@functools.lru_cache(maxsize=None)
def _measured(repeats: int, peak_sweeps: int, mix_sweeps: int) -> tuple:
    peak_src, peak_per = _peak_source(PEAK_STEPS, PEAK_CHAINS)
    peak = _compile(peak_src, "peak", fastmath={"contract"})
    a = np.random.default_rng(0).uniform(0.1, 0.5, PEAK_SIZE)
    t_peak = _best_time(peak, (a, peak_sweeps), repeats)
    mix = iteration_mix()
    mix_src, mix_per, done = _mix_source(mix, MIX_FLOPS, MIX_CHAINS)
    loop = _compile(mix_src, "mix", error_model="numpy")
    b = np.random.default_rng(1).uniform(0.1, 0.5, MIX_SIZE)
    t_mix = _best_time(loop, (b, mix_sweeps), repeats)
    if not math.isfinite(loop(b, 1)):
        raise RuntimeError("the realistic loop produced non-finite values")
    return (peak_per * PEAK_SIZE * peak_sweeps / t_peak,
            mix_per * MIX_SIZE * mix_sweeps / t_mix, dict(done), mix)


def measured_flop_rate(repeats: int = REPEATS, peak_sweeps: int = PEAK_SWEEPS,
                       mix_sweeps: int = MIX_SWEEPS) -> dict:
    """Single-core flop rates of this machine [flop/s], measured once per process.

    Parameters
    ----------
    repeats : int
        Timings of each loop; the fastest is kept.
    peak_sweeps, mix_sweeps : int
        Sweeps over the array per timing (more gives steadier numbers).

    Returns
    -------
    dict
        ``peak`` (vectorised FMA ceiling), ``realistic`` (the iteration's operation mix,
        scalar, compiled like the kernels), ``mix`` (operations per flop that the
        realistic loop reproduces) and ``mix_loop`` (its operations per element).
    """
    peak, realistic, done, mix = _measured(repeats, peak_sweeps, mix_sweeps)
    return {"peak": peak, "realistic": realistic, "mix": mix, "mix_loop": done}


def floor_seconds(elements: int = ELEMENTS, rate: str = "realistic") -> float:
    """The floor of one Newton iteration [s]: its flops divided by a measured rate.

    ``rate="realistic"`` is the floor issue 6 compares against; ``"peak"`` gives the
    hardware bound (see the module docstring for why that is not the floor).
    """
    if rate not in ("realistic", "peak"):
        raise ValueError(f"rate must be 'realistic' or 'peak', not {rate!r}")
    return newton_iteration_flops(elements)["total"] / measured_flop_rate()[rate]


def main():
    res = newton_iteration_flops()
    print(f"one Newton iteration, {ELEMENTS} elements (n = {res['n']}, "
          f"{res['points']} adhesion points):")
    for part in ("beam", "adhesion", "factorization", "solves", "total"):
        ops = res["operations"][part]
        print(f"  {part:14s} {res[part]:9d} flops  (div {ops.get('div', 0)}, "
              f"trig {ops.get('trig', 0)})")
    for name, k in res["kernels"].items():
        print(f"  kernel {name}: {flops(k['written'])} flops as written, "
              f"{flops(k['distinct'])} distinct, trig {k['distinct']['trig']}")
    rates = measured_flop_rate()
    print(f"rates: peak {rates['peak'] / 1e9:.2f} Gflop/s, "
          f"realistic {rates['realistic'] / 1e9:.2f} Gflop/s")
    print(f"floor: {1e6 * floor_seconds():.1f} µs (realistic), "
          f"{1e6 * floor_seconds(rate='peak'):.1f} µs (peak)")


if __name__ == "__main__":
    main()
