"""The engine settings the exact O(1) test problems are traced with.

``ContinuationOptions()`` defaults to the scene's settings (peelcont.defaults: the
gecko strip's Δλ cap, λ bounds, tolerance 1e-8, three eigenvalues). The small exact
problems of these tests check the engine to near machine precision and need no Δλ
cap nor λ bounds unless they state them, so they start from these settings instead.
"""

import math

from peelcont.continuation import ContinuationOptions

#: Tight tolerances, short steps, no caps, bounds or eigenvalues unless a test asks.
EXACT = {"min_step": 1e-10, "max_step": 5.0, "max_lambda_step": math.inf, "tolerance": 1e-10,
         "max_steps": 20000, "lambda_max": math.inf, "lambda_min": -math.inf,
         "n_eigenvalues": 0}


def exact_options(**changes) -> ContinuationOptions:
    """``ContinuationOptions`` with :data:`EXACT`, then ``changes``."""
    return ContinuationOptions(**{**EXACT, **changes})
