"""Hypothesis profiles for the hardening tests: the default suite draws few examples
(bounded time) from a fixed seed, so that a run of the suite is repeatable;
``--hypothesis-profile=slow`` (or HYPOTHESIS_PROFILE=slow) draws many, at random."""

import os

from hypothesis import HealthCheck, settings

settings.register_profile("hardening-default", max_examples=12, deadline=None,
                          derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
settings.register_profile("slow", deadline=None,
                          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "hardening-default"))
