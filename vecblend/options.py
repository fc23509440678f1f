"""Options are strings at the edge of the API: each is checked once, with an error that lists
the valid choices (as shapely's ``ParamEnum`` does)."""

from __future__ import annotations

__all__ = ["choice"]


def choice(name: str, value: str, valid: tuple[str, ...]) -> str:
    """``value`` if it is one of ``valid``, else a ``ValueError`` naming the choices.

    >>> choice("method", "merge", ("work", "merge"))
    'merge'
    """
    if value not in valid:
        raise ValueError(f"{value!r} is not a valid {name}, must be one of {', '.join(map(repr, valid))}")
    return value
