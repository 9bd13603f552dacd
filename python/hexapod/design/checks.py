"""Checks of the numbers a design family, bound, constraint or task space is given (found by
fuzz/python/fuzz_design_family.py): a wrong type is a TypeError, an integer beyond the float range
or a non-finite value a HexapodError (a ValueError), each naming the field; never an
OverflowError, an AttributeError, or a bool / string / complex number taken as a number."""
from __future__ import annotations

import math
import numbers
from typing import Any

import numpy as np

from ..geometry_io import GeometryFileError, _short

__all__ = ["real", "finite", "pair"]


def real(value: Any, what: str) -> float:
    """``value`` as a float if it is a real number (a Python or numpy int or float, not a bool)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{what} must be a number (got {_short(value)})")
    try:
        return float(value)
    except OverflowError:  # an integer beyond the float range
        raise GeometryFileError(f"{what} must be finite (got an integer beyond the float range, "
                                f"{int(value).bit_length()} bits)") from None


def finite(value: Any, what: str) -> float:
    v = real(value, what)
    if not math.isfinite(v):
        raise GeometryFileError(f"{what} must be finite (got {v!r})")
    return v


def pair(value: Any, what: str) -> tuple[Any, Any]:
    """A (lower, upper) pair: a tuple, list or array of two items."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__len__") or len(value) != 2:
        raise TypeError(f"{what} must be a (lower, upper) pair (got {_short(value)})")
    return value[0], value[1]
