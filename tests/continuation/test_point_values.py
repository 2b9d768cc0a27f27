"""A problem's named per-point values (``Linearization.values``): kept with every accepted
point, in the branch, its CSV and npz files and its checkpoints."""

import csv
import dataclasses

import numpy as np

from peelcont.continuation import Branch, ContinuationOptions, continuation
from peelcont.continuation.fields import POINT_FIELDS, descriptions
from peelcont.continuation.point import Point
from tests.continuation.test_checkpoint import assert_identical
from tests.problems.multi_fold import MultiFold


class Labelled(MultiFold):
    """MultiFold reporting sin q and the stored energy again as named values."""

    def linearize(self, q, lam):
        lin = super().linearize(q, lam)
        if not lin.admissible:
            return lin
        return dataclasses.replace(lin, values={"sin_q": float(np.sin(q[0])),
                                                "energy": lin.energies["total"]})


def _branch(**changes):
    return continuation(Labelled(lambda_max=6.0),
                        ContinuationOptions(lambda_max=6.0, state_stride=1, **changes))


def test_values_are_the_points_own():
    b = _branch()
    assert set(b.values) == {"sin_q", "energy"}
    assert np.array_equal(b.values["sin_q"], np.sin(b.states[:, 0]))
    assert np.array_equal(b.values["energy"], b.energies["total"])


def test_values_in_csv_and_files(tmp_path):
    b = _branch()
    paths = b.save(tmp_path, "v")
    with open(paths["csv"], newline="") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["value_sin_q"]) for r in rows] == b.values["sin_q"].tolist()
    header = list(rows[0])
    assert header[1:1 + len(POINT_FIELDS)] == [f.name for f in POINT_FIELDS]
    loaded = Branch.load(tmp_path, "v")
    assert loaded.values.keys() == b.values.keys()
    assert loaded.values["sin_q"].tobytes() == b.values["sin_q"].tobytes()
    assert b.summary()["fields"] == descriptions()


def test_values_survive_a_checkpoint(tmp_path):
    ck = tmp_path / "ck.npz"
    opts = dict(checkpoint_every=1000, checkpoint_path=str(ck))
    reference = _branch(**opts)
    short = _branch(max_steps=7, **opts)
    assert short.stop_reason == "max_steps"
    resumed = continuation(Labelled(lambda_max=6.0),
                           ContinuationOptions(lambda_max=6.0, state_stride=1, **opts),
                           resume=ck)
    assert_identical(reference, resumed)


def test_a_solved_point_has_every_field_the_dataclass_has():
    """Point.solved (the engine's constructor) takes each field of Point, by name, and
    gives the point Point(...) gives: a field added to Point and not to solved fails."""
    values = {f.name: object() for f in dataclasses.fields(Point)}
    a, b = Point.solved(**values), Point(**values)
    assert a.__dict__.keys() == b.__dict__.keys()
    assert all(a.__dict__[k] is b.__dict__[k] for k in a.__dict__)
