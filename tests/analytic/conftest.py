"""Shared fixtures of the analytic tests."""

import pytest

from peelcont.analytic import reference_values

from .scenes import make_scene


@pytest.fixture(scope="session")
def gecko_scene():
    return make_scene()


@pytest.fixture(scope="session")
def gecko_reference(gecko_scene):
    """reference_values of the gecko strip, computed once."""
    return reference_values(gecko_scene)
