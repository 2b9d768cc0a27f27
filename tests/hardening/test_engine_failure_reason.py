"""A numerical failure must say why (issue 17: 8 of 25 fuzzed failures ended in an empty
"(last rejection: )"). The defect is the engine's (peelcont/continuation, being
rewritten on another branch): this test replays it and is expected to fail until that
rewrite is merged; it is strict, so that the fix shows as XPASS and the mark is removed.
"""

import pytest

import peelcont


@pytest.mark.xfail(strict=True, reason="engine defect: a step capped below min_step before "
                   "any Newton attempt fails with an empty '(last rejection: )'")
def test_a_numerical_failure_always_says_why():
    # |Δλ| ≤ 1e-300 caps the first step below min_step before any attempt is rejected
    branch = peelcont.trace("gecko", {"mesh.elements": 8, "continuation.max_steps": 20,
                                      "continuation.max_lambda_step": 1e-300})
    assert branch.status == "failed"
    assert "(last rejection: )" not in branch.message
