"""Peeling work both ways: the Hermite integral against the energy identity and exact
closed forms; quadrature order."""

import numpy as np
import pytest

from peelcont.continuation import continuation
from tests.continuation.options_exact import exact_options
from peelcont.continuation.work import hermite_work, relative_difference
from tests.problems.adhesive_spring import AdhesiveSpring
from tests.problems.multi_fold import Embedded, MultiFold
from tests.problems.snap_through import SnapThrough1D
from tests.problems.von_mises import VonMisesSpring


@pytest.mark.parametrize("deg", [0, 1, 2, 3])
def test_hermite_rule_is_exact_for_cubics(deg):
    rng = np.random.default_rng(deg)
    cf, cg = rng.standard_normal((2, deg + 1))
    f, g = np.polynomial.Polynomial(cf), np.polynomial.Polynomial(cg)
    h = 0.7
    exact = (f * g.deriv()).integ()(h) - (f * g.deriv()).integ()(0)
    got = hermite_work(f(0), f.deriv()(0), f(h), f.deriv()(h),
                       g(0), g.deriv()(0), g(h), g.deriv()(h), h)
    assert got == pytest.approx(exact, rel=1e-14, abs=1e-14)


def test_adhesive_peeling_work_matches_closed_form():
    p = AdhesiveSpring()
    b = continuation(p, exact_options(max_step=0.05, n_eigenvalues=1))
    exact = p.peeling_work_exact()
    assert b.peeling_work_until == "snap-off"
    assert b.peeling_work_energy == pytest.approx(exact, rel=1e-12)
    assert b.peeling_work == pytest.approx(exact, rel=2e-6)
    assert b.work_agreement  # default work_tolerance 1e-6
    # the integral is taken to the located snap-off point, not to a grid point
    assert b.peeling_work_trapezoid == pytest.approx(exact, rel=1e-3)
    assert relative_difference(b.peeling_work_trapezoid, exact) > \
        relative_difference(b.peeling_work, exact)


def test_spring_truss_peeling_work_matches_closed_form():
    p = VonMisesSpring()
    b = continuation(p, exact_options(lambda_max=p.lambda_max, max_step=0.025))
    hf = p.h_at(p.L0 * p.a ** 2 / (1 + p.ks / (2 * p.k)))
    exact = p.exact_energy_at_h(hf) - p.exact_energy_at_h(p.h0)
    assert b.peeling_work_energy == pytest.approx(exact, rel=1e-9)
    assert b.peeling_work == pytest.approx(exact, rel=2e-6)


@pytest.mark.parametrize("make", [MultiFold, lambda: Embedded(MultiFold())],
                         ids=["multi-fold", "embedded"])
def test_energy_identity_along_whole_branch_converges_at_fourth_order(make):
    errs = []
    for ms in (0.1, 0.05):
        p = make()
        # steps set by max_step alone (no reaction guard): the quadrature's order shows
        b = continuation(p, exact_options(lambda_max=min(p.lambda_max, 6.0),
                                                max_step=ms, max_angle=0.2,
                                                reaction_tolerance=1.0))
        E = b.energies["total"]
        errs.append(np.abs(b.work - (E - E[0])).max())
    assert errs[1] < 2e-6
    assert errs[0] / errs[1] > 8  # O(h^4): 16 in the limit


def test_load_control_work_is_lambda_d_reaction():
    p = SnapThrough1D()
    b = continuation(p, exact_options(lambda_max=1.0, max_step=0.025))
    q = b.reaction[-1]
    assert b.work[-1] == pytest.approx(p.exact_energy(q) - p.exact_energy(0.0), rel=1e-7)
    so = b.snap_off
    assert so.work == pytest.approx(p.exact_energy(so.reaction), rel=2e-7)
