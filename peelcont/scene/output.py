"""The ``[output]`` section: what a run keeps and writes."""

from __future__ import annotations

from dataclasses import dataclass

from peelcont.scene.parameter import flag, integer
from peelcont.scene.section import Section


@dataclass(frozen=True)
class Output(Section):
    """What a run keeps in memory and writes to its output folder.

    Parameters
    ----------
    state_stride : int
        Keep every ``state_stride``-th converged state (nodal unknowns) in the
        branch, ``state_stride >= 0``; 1 keeps every state, 0 none (the scalar
        curves are always kept). Default 1.
    checkpoint_every : int
        Write a checkpoint every this many continuation steps, so a long run can
        be resumed, ``checkpoint_every >= 0``; 0 turns checkpoints off.
        Default 500.
    plot : bool
        Write the figure of the branch. Default true.

    Raises
    ------
    SceneValueError
        A value has the wrong type or is out of range.
    """

    section_name = "output"

    state_stride: int = integer(1, "keep every n-th state (0: none)", ge=0)
    checkpoint_every: int = integer(500, "checkpoint every n steps (0: off)", ge=0)
    plot: bool = flag(True, "write the figure")
