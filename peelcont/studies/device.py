"""Loading device: the snap-off point and peeling work under a spring of stiffness k, rigid to soft.

Beyond the paper. The gecko strip of docs/theory.md §3 (300 elements, E = E0) pulled
through a linear spring of stiffness k per unit width (``loading.control = "spring"``,
peelcont/model/device.py). Its equilibria are the displacement-controlled ones; it
snaps where dP/du = −k on the displacement branch. From one traced displacement branch
the snap point is read for every k from 1e-8 to 10 GPa (post-processing); at
``CHECKED`` stiffnesses the continuation with the spring in the problem is traced too
and both must agree to 1e-6 (``max_relative_difference``). k → ∞ reproduces the fold
of u (displacement control), k → 0 the force maximum (force control).

The peeling work is the work of the device, Π + ½P²/k at the snap minus at the start
(the spring's energy included); the strip's own share Π is listed beside it. Softening
the spring moves the snap from the fold of u (148 nm at E0) down to the force maximum
(21 nm): the strip's share falls to the work up to the maximum, while the device's work
grows without bound, the soft spring storing ½P_max²/k.

A gecko seta: its measured spring constant is about 0.08 N/m (Autumn et al. 2006). In
this per-width model a device of spring constant k_s acting on a strip of width b is
k = k_s / b. Two readings are marked: the seta pulling one spatula (b = 200 nm, a
spatula's width: k = 4e-4 GPa) and the seta shared by its ~1000 spatulae in parallel
(b = 1000 × 200 nm: k = 4e-7 GPa, force control in effect).

Quick mode: 100 elements, six stiffnesses, two checked; seconds.

Run: ``peelcont study device [--quick]`` or ``python studies/device.py [--quick]
[--out DIR]``; writes ``device.csv`` (one row per k), ``.json`` and ``.png``.
"""

from __future__ import annotations

import sys

import numpy as np

from peelcont.studies._common import figure, study_main, write_study

NAME = "device"

#: Seta spring constant [N/m] (Autumn et al. 2006), spatula width [nm], spatulae per seta.
K_SETA, SPATULA_WIDTH, SPATULAE_PER_SETA = 0.08, 200.0, 1000
#: k = k_s / b in GPa (N/m per nm of width is 1e9 N/m² = 1 GPa).
K_ONE_SPATULA = K_SETA / SPATULA_WIDTH
K_SHARED = K_SETA / (SPATULA_WIDTH * SPATULAE_PER_SETA)

STIFFNESSES = tuple(float(k) for k in np.logspace(-8, 1, 19))
CHECKED = (1e-4, 1e-2)
ELEMENTS = 300
QUICK_STIFFNESSES = (1e-7, 1e-5, 1e-4, 1e-3, 1e-2, 1.0)
QUICK_CHECKED = (1e-3,)
QUICK_ELEMENTS = 100

#: The device displacement reaches w + P/k: a soft spring needs a long λ range.
SPRING = {"loading.control": "spring", "continuation.lambda_max": 1e12,
          "continuation.max_lambda_step": 1e9}


def run(quick: bool = False) -> dict:
    """Post-process one displacement branch for every k; trace the checked ones."""
    from peelcont.api import trace_scene
    from peelcont.model.device import spring_snap_off

    ks = QUICK_STIFFNESSES if quick else STIFFNESSES
    checked = QUICK_CHECKED if quick else CHECKED
    ov = {"mesh.elements": QUICK_ELEMENTS if quick else ELEMENTS}
    traced = trace_scene("gecko", ov, options={"stop": "snap-off"}, plot=False)
    b, so = traced.branch, traced.branch.snap_off
    rows = []
    for k in ks:
        s = spring_snap_off(b, traced.problem, k)
        if s is None:  # stiffer than the branch resolves: the fold of u itself
            continue
        rows.append({"k": k, "u": s.u, "device_u": s.device_u, "force": s.force,
                     "peeling_work": s.peeling_work + 0.5 * s.force**2 / k,
                     "strip_work": s.peeling_work})
    checks = []
    for k in checked:
        s = spring_snap_off(b, traced.problem, k)
        sb = trace_scene("gecko", {**ov, **SPRING, "loading.stiffness": k},
                         options={"stop": "snap-off"}, plot=False).branch
        c = sb.snap_off
        W = s.peeling_work + 0.5 * s.force**2 / k
        checks.append({"k": k, "post_u": s.u, "continuation_u": c.lam,
                       "post_W": W, "continuation_W": sb.peeling_work_energy,
                       "relative_difference": max(abs(c.lam - s.u) / s.u,
                                                  abs(c.reaction - s.force) / s.force,
                                                  abs(sb.peeling_work_energy - W) / W)})
    key = {"rigid": {"u": so.lam, "force": so.reaction, "peeling_work": b.peeling_work_energy},
           "force_maximum": b.peak_reaction,
           "seta_one_spatula_k": K_ONE_SPATULA, "seta_shared_k": K_SHARED,
           "checks": checks,
           "max_relative_difference": max(c["relative_difference"] for c in checks)}
    table = {c: [r[c] for r in rows] for c in rows[0]}
    return {"name": NAME, "quick": quick,
            "parameters": {"stiffnesses_GPa": list(ks), "checked": list(checked), **ov},
            "key": key, "table": table}


def plot(result):
    t, key = result["table"], result["key"]
    fig, (left, right) = figure(2, width=5.5, height=4.2)
    left.semilogx(t["k"], t["u"], "o-", label="strip end u at the snap")
    left.axhline(key["rigid"]["u"], color="k", ls=":", label="rigid device (fold of u)")
    right.semilogx(t["k"], t["peeling_work"], "o-", label="device work Π + P²/2k")
    right.semilogx(t["k"], t["strip_work"], "s--", ms=4, label="strip alone Π")
    right.axhline(key["rigid"]["peeling_work"], color="k", ls=":", label="rigid device")
    for ax in (left, right):
        for kk, lab in ((key["seta_one_spatula_k"], "seta, one spatula"),
                        (key["seta_shared_k"], "seta, shared by 1000")):
            ax.axvline(kk, color="g", ls="--", lw=1)
            ax.text(kk, ax.get_ylim()[1], lab, rotation=90, va="top", fontsize="small")
        ax.set_xlabel("device stiffness k per width (GPa = N/m per nm)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize="small")
    left.set(ylabel="u (nm)", title="snap-off point under a spring")
    right.set_yscale("log")
    right.set(ylabel="peeling work (nJ/m)", title="work to the snap")
    return fig


def write(result, out_dir=None):
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
