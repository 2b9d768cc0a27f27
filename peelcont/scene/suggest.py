"""Close-match suggestions for misspelt scene keys, sections and names."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def close_match(word: str, options: Iterable[str]) -> str | None:
    """Return the option closest to ``word``, or None when nothing is close.

    Case is ignored, so ``Nu`` suggests ``nu``. A truncated or extended key
    (``gauss`` for ``gauss_points``, ``max_step_size`` for ``max_step``) is matched by
    prefix first, because :func:`difflib.get_close_matches` scores those poorly;
    otherwise difflib decides.
    """
    by_lower = {option.lower(): option for option in options}
    word = str(word).lower()
    if word in by_lower:
        return by_lower[word]
    prefixed = [o for o in by_lower
                if len(word) >= 3 and len(o) >= 3 and (o.startswith(word) or word.startswith(o))]
    pool = prefixed or list(by_lower)
    cutoff = 0.0 if prefixed else 0.6
    found = difflib.get_close_matches(word, pool, n=1, cutoff=cutoff)
    return by_lower[found[0]] if found else None


def did_you_mean(word: str, options: Iterable[str], template: str = "{}") -> str:
    """Return ``" (did you mean X?)"`` for the close match of ``word``, or ``""``.

    ``template`` spells the suggestion, e.g. ``"[{}]"`` for a section.
    """
    match = close_match(word, options)
    return f" (did you mean {template.format(match)}?)" if match else ""
