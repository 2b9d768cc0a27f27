"""Close-match suggestions for misspelt scene keys, sections and names."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def close_match(word: str, options: Iterable[str]) -> str | None:
    """Return the option closest to ``word``, or None when nothing is close.

    The comparison ignores case, so ``Nu`` suggests ``nu`` and ``e`` suggests ``E``;
    :func:`difflib.get_close_matches` does the rest.
    """
    by_lower = {option.lower(): option for option in options}
    found = difflib.get_close_matches(str(word).lower(), list(by_lower), n=1, cutoff=0.6)
    return by_lower[found[0]] if found else None


def did_you_mean(word: str, options: Iterable[str], template: str = "{}") -> str:
    """Return ``" (did you mean X?)"`` for the close match of ``word``, or ``""``.

    ``template`` spells the suggestion, e.g. ``"[{}]"`` for a section.
    """
    match = close_match(word, options)
    return f" (did you mean {template.format(match)}?)" if match else ""
