"""A numerical failure must say why (issue 17: 8 of 25 fuzzed failures ended in an empty
"(last rejection: )"): this test replays one of them."""

import pytest

import peelcont


def test_a_numerical_failure_always_says_why():
    # |Δλ| ≤ 1e-300 caps the first step below min_step before any attempt is rejected
    branch = peelcont.trace("gecko", {"mesh.elements": 8, "continuation.max_steps": 20,
                                      "continuation.max_lambda_step": 1e-300})
    assert branch.status == "failed"
    assert "(last rejection: )" not in branch.message and "min_step" in branch.message
