"""Fig 2: Kendall's peeling force F(α) for w = w∞/2, w∞, 2w∞, normalised by EA and by F_ref.

Kendall's energy balance for an extensible strip without bending stiffness (theory §6),
F/EA = √((1 − cos α)² + 2w/(Eh)) − (1 − cos α), for the reference strip E = 2 GPa,
h = 10 nm (EA = E h = 20 N/m, docs/theory.md §3) and the Lennard-Jones work of adhesion
w∞ = 30.66 mJ/m² (A_H = 0.1 GPa·nm³, r0 = 0.4 nm), at w = γ w∞ with γ = 1/2, 1, 2,
for α from 0 to 180° (181 angles; 19 in quick mode).

Left panel: F/EA. Right panel: F/F_ref, with F_ref the γ = 1 force at the same angle.
That ratio is √γ at α = 0 (F = √(2 w E h): stretching pays for the adhesion) and tends
to γ once w/(Eh) ≪ 1 − cos α (F ≈ w / (1 − cos α): inextensible peeling). Here
w∞/(Eh) = 1.5e-3 and the ratio is within 1 % of γ beyond about 45°.

Run: ``peelcont study kendall [--quick]`` or ``python studies/kendall.py [--quick]
[--out DIR]``; writes ``kendall.csv`` (one row per angle), ``kendall.json`` (key
numbers) and ``kendall.png`` into the ``--out`` folder (by default the current folder;
the script's default is ``studies/output``).
"""

from __future__ import annotations

import math
import sys

import numpy as np

from peelcont.analytic import kendall_force, work_of_adhesion
from peelcont.studies._common import figure, study_main, write_study

NAME = "kendall"

#: Young's modulus, GPa, and thickness, nm, of the reference strip (docs/theory.md §3).
E = 2.0
H = 10.0

#: Works of adhesion as multiples γ of w∞.
GAMMAS = (0.5, 1.0, 2.0)

#: Peeling angles, degrees.
ANGLES_DEG = np.linspace(0.0, 180.0, 181)
QUICK_ANGLES_DEG = np.linspace(0.0, 180.0, 19)

#: Angle of the key force value (docs/theory.md §6 quotes Kendall at 90°), degrees.
KEY_ANGLE_DEG = 90.0


def _label(gamma):
    return f"gamma={gamma:g}"


def run(quick: bool = False) -> dict:
    """F/EA and F/F_ref on the angle grid, and the key numbers (module docstring)."""
    degrees = QUICK_ANGLES_DEG if quick else ANGLES_DEG
    alpha = np.radians(degrees)
    w_inf = work_of_adhesion()
    axial = E * H
    reference = kendall_force(E, H, w_inf, alpha)
    table = {"alpha_deg": degrees.tolist()}
    ratios = {}
    for gamma in GAMMAS:
        force = kendall_force(E, H, gamma * w_inf, alpha)
        table[f"F_over_EA_{_label(gamma)}"] = (force / axial).tolist()
        ratios[gamma] = force / reference
        table[f"F_over_Fref_{_label(gamma)}"] = ratios[gamma].tolist()
    key_alpha = math.radians(KEY_ANGLE_DEG)
    key = {
        "w_inf": w_inf,
        "w_inf_over_Eh": w_inf / axial,
        "force_90": kendall_force(E, H, w_inf, key_alpha),
        "force_90_by_gamma": {_label(g): kendall_force(E, H, g * w_inf, key_alpha)
                              for g in GAMMAS},
        "F_over_EA_at_0": {_label(g): kendall_force(E, H, g * w_inf, 0.0) / axial
                           for g in GAMMAS},
        "F_over_Fref_at_0": {_label(g): float(ratios[g][0]) for g in GAMMAS},
        "F_over_Fref_at_180": {_label(g): float(ratios[g][-1]) for g in GAMMAS},
    }
    parameters = {"E": E, "h": H, "gammas": list(GAMMAS),
                  "angles_deg": [float(degrees[0]), float(degrees[-1]), len(degrees)]}
    return {"name": NAME, "quick": quick, "parameters": parameters, "key": key,
            "table": table}


def plot(result):
    """Fig 2: F/EA (left, log scale) and F/F_ref with its limits √γ and γ (right)."""
    table = result["table"]
    degrees = table["alpha_deg"]
    fig, (left, right) = figure(2)
    for gamma in result["parameters"]["gammas"]:
        label = f"w = {gamma:g} w∞"
        line, = left.semilogy(degrees, table[f"F_over_EA_{_label(gamma)}"], label=label)
        right.plot(degrees, table[f"F_over_Fref_{_label(gamma)}"], color=line.get_color(),
                   label=label)
        for limit, style in ((math.sqrt(gamma), ":"), (gamma, "--")):
            right.axhline(limit, color=line.get_color(), lw=0.8, ls=style)
    left.set(xlabel="peeling angle α (°)", ylabel="F / EA", title="Kendall force")
    right.set(xlabel="peeling angle α (°)", ylabel="F / F_ref",
              title="normalised by the w∞ force (dotted √γ, dashed γ)")
    for ax in (left, right):
        ax.set_xlim(0, 180)
        ax.set_xticks(range(0, 181, 30))
        ax.grid(alpha=0.3)
        ax.legend()
    return fig


def write(result, out_dir=None):
    """Write kendall.csv, kendall.json and kendall.png into ``out_dir``."""
    return write_study(NAME, result, out_dir, plot)


def main(argv=None):
    return study_main(__doc__, run, write, argv)


if __name__ == "__main__":
    sys.exit(main())
