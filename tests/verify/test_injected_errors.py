"""A deliberately wrong tangent, gradient, ∂R/∂λ or restriction fails, and the report
names the offending entry (row, column, state)."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from peelcont.cli import main
from peelcont.model import PeelingProblem
from peelcont.verify import VerifyOptions, verify_scene
from peelcont.verify.report import dof_name
from tests.verify.helpers import SMALL, small_scene

OPTIONS = VerifyOptions(points=2)
NODE = 6
ROW, COL = 3 * (NODE + 1) + 1, 3 * NODE + 1  # K[u_y of node 7, u_y of node 6]


@pytest.fixture
def wrong_tangent(monkeypatch):
    """K[ROW, COL] (and so K[COL, ROW]) off by 1e-4 of the diagonal, R untouched."""
    real = PeelingProblem.assemble_full

    def assemble_full(self, u, R, band, stiffness=None, energy=None):
        out = real(self, u, R, band, stiffness=stiffness, energy=energy)
        band[ROW - COL, COL] += 1e-4 * abs(band[0, COL])
        return out

    monkeypatch.setattr(PeelingProblem, "assemble_full", assemble_full)


def failed(report):
    return [(s.name, c) for s, c in report.failures()]


def test_a_wrong_tangent_entry_fails_every_state_and_is_named(wrong_tangent):
    report = verify_scene(small_scene(), options=OPTIONS)
    assert not report.passed
    for s in report.states:
        assert not s.passed, s.name
        bad = [c for c in s.checks if not c.passed]
        assert {(c.name, c.part) for c in bad} <= {("tangent", "total"),
                                                  ("tangent", "adhesion"),
                                                  ("restriction", "free")}
        c = next(c for c in s.checks if (c.name, c.part) == ("tangent", "total"))
        assert not c.passed and c.worst.error > 1e-5
        assert {c.worst.row, c.worst.column} == {ROW, COL}
        assert not c.outside_band
        # the free restriction is consistent with the (wrong) full tangent
        assert next(c for c in s.checks if c.name == "restriction").passed
        assert f"column {dof_name(c.worst.column)}" in s.line()
    assert "FAIL" in report.verdict() and "state initial" in report.verdict()


def test_the_command_exits_1_and_names_the_entry(wrong_tangent, capsys):
    args = ["verify", "gecko", *[x for s in SMALL for x in ("--set", s)], "--points", "1",
            "--json"]
    assert main(args) == 1
    out = capsys.readouterr().out.strip().splitlines()
    summary = json.loads(out[-1])
    assert summary["verdict"] == "fail" and summary["passed"] is False
    first = summary["failures"][0]
    assert first["state"] == "initial" and first["check"] == "tangent"
    assert {first["row"], first["column"]} == {ROW, COL}
    names = {f"row {dof_name(ROW)}, column {dof_name(COL)}",
             f"row {dof_name(COL)}, column {dof_name(ROW)}"}
    assert any(n in out[-2] for n in names)  # the verdict line
    assert sum(line.startswith("FAIL") for line in out[1:-2]) == len(summary["states"])


def test_a_wrong_gradient_entry_is_named(monkeypatch):
    """R off by a constant at one DOF: the gradient check fails there, the tangent (the
    derivative of that R) stays right."""
    real = PeelingProblem.assemble_full
    row = 3 * 4 + 2  # θ of node 4

    def assemble_full(self, u, R, band, stiffness=None, energy=None):
        out = real(self, u, R, band, stiffness=stiffness, energy=energy)
        R[row] += 1e-3 * self.force_scale()
        return out

    monkeypatch.setattr(PeelingProblem, "assemble_full", assemble_full)
    report = verify_scene(small_scene(), options=VerifyOptions(points=1, stress=False))
    for s in report.states:
        by = {(c.name, c.part): c for c in s.checks}
        g = by[("gradient", "total")]
        assert not g.passed and g.worst.row == row
        assert by[("tangent", "total")].passed


def test_a_coupling_outside_the_band_is_named(monkeypatch):
    """R_i depending on a DOF 12 places away (no banded tangent can hold that): the tangent
    check fails at exactly that entry, marked as outside the band."""
    real = PeelingProblem.assemble_full
    i, j = 3 * 3 + 1, 3 * 7 + 1

    def assemble_full(self, u, R, band, stiffness=None, energy=None):
        out = real(self, u, R, band, stiffness=stiffness, energy=energy)
        R[i] += 1e-2 * self.force_scale() * u[j]
        return out

    monkeypatch.setattr(PeelingProblem, "assemble_full", assemble_full)
    report = verify_scene(small_scene(), options=VerifyOptions(points=1, stress=False))
    for s in report.states:
        c = next(c for c in s.checks if (c.name, c.part) == ("tangent", "total"))
        assert not c.passed and (c.worst.row, c.worst.column) == (i, j) and c.outside_band
        assert "outside the band" in s.line()


def test_a_wrong_dR_dlambda_entry_is_named(monkeypatch):
    real = PeelingProblem.dR_dlam

    def dR_dlam(self, q, lam):
        d = real(self, q, lam)
        k = int(np.argmax(np.abs(d)))
        d[k] *= 1.001
        return d

    monkeypatch.setattr(PeelingProblem, "dR_dlam", dR_dlam)
    report = verify_scene(small_scene(), options=VerifyOptions(points=1, stress=False))
    p = PeelingProblem(small_scene())
    for s in report.states:
        by = {c.name: c for c in s.checks}
        assert not by["dR/dλ"].passed and by["dR/dλ"].worst.row in set(p.free_dofs.tolist())
        assert by["tangent"].passed


def test_a_wrong_restriction_is_named(monkeypatch):
    """The engine's free tangent with one entry moved: found without differences."""
    real = PeelingProblem.linearize

    def linearize(self, q, lam):
        lin = real(self, q, lam)
        ab = np.array(lin.tangent)
        ab[1, 10] += 1e-6 * abs(ab[0, 10])
        return dataclasses.replace(lin, tangent=ab)

    monkeypatch.setattr(PeelingProblem, "linearize", linearize)
    report = verify_scene(small_scene(), options=VerifyOptions(points=1, stress=False))
    p = PeelingProblem(small_scene())
    rows = {int(p.free_dofs[10]), int(p.free_dofs[11])}
    for s in report.states:
        c = next(c for c in s.checks if c.name == "restriction")
        assert not c.passed and {c.worst.row, c.worst.column} == rows
