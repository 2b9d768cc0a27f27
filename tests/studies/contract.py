"""The study contract (see peelcont/studies_cli.py), asserted once for every study."""

import json

from peelcont import studies_cli


def assert_follows_contract(name: str, result: dict) -> None:
    """``name`` is discovered from its file, its module defines NAME, a one-line summary,
    run/write/main, and its quick ``result`` is JSON without NaN or infinity."""
    info = studies_cli.discover()[name]
    assert info.path.name == name.replace("-", "_") + ".py"
    module = studies_cli.load_study(name)
    assert module.NAME == name
    assert info.summary and info.summary == module.__doc__.strip().splitlines()[0]
    for attribute in ("run", "write", "main"):
        assert callable(getattr(module, attribute))
    assert result["quick"] is True and isinstance(result["key"], dict)
    json.dumps(result, allow_nan=False)
