"""Short texts of numbers, sample times and durations, as scenario messages show them
(`780`, `83.45`, `2.5s`, `20ms`).

Owns only these formatting helpers, shared by the other modules of the package; it must
not import any of them.
"""

from __future__ import annotations

import math
from typing import Any, Optional


def number_text(x: Any) -> str:
    """780, 83.45, 1e+20: a number as short as it reads exactly (None is -inf, a lower
    bound that is not given)."""
    if x is None:
        return "-inf"
    if isinstance(x, float):
        if math.isnan(x) or math.isinf(x):
            return str(x)
        if x == int(x) and abs(x) < 1e15:
            return str(int(x))
        return f"{x:.6g}"
    return str(x)


def time_text(seconds: float) -> str:
    """83.45: a sample time in seconds, to two decimals."""
    return f"{seconds:.2f}"


def duration_text(ns: Optional[float]) -> str:
    """80s, 2.5s, 20ms: a short text for a duration in ns."""
    if ns is None:
        return "?"
    if ns and abs(ns) < 1e9:
        ms = ns / 1e6
        return f"{number_text(float(ms))}ms"
    return f"{number_text(float(ns / 1e9))}s"
