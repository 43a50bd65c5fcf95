"""Linear scaling between engineering units and raw converter counts."""

from __future__ import annotations

from ..semantics.types import Elementary
from .channel import as_finite, as_int


class LinearScale:
    """The straight line through (eng_min, raw_min) and (eng_max, raw_max).

    Either range may be reversed (eng_min > eng_max inverts the signal); neither may be
    empty. The raw range must lie inside the range of the raw type. `where` names the
    channel in error messages."""

    __slots__ = ("eng_min", "eng_max", "raw_min", "raw_max", "raw_low", "raw_high")

    def __init__(self, where: str, eng_min: float, eng_max: float, raw_min: int,
                 raw_max: int, raw_type: Elementary):
        self.eng_min = as_finite(where, "eng_min", eng_min)
        self.eng_max = as_finite(where, "eng_max", eng_max)
        if self.eng_min == self.eng_max:
            raise ValueError(f"{where}: the engineering range is empty "
                             f"(eng_min == eng_max == {self.eng_min!r})")
        self.raw_min = as_int(where, "raw_min", raw_min)
        self.raw_max = as_int(where, "raw_max", raw_max)
        if self.raw_min == self.raw_max:
            raise ValueError(f"{where}: the raw range is empty "
                             f"(raw_min == raw_max == {self.raw_min})")
        low, high = raw_type.range
        for name, raw in (("raw_min", self.raw_min), ("raw_max", self.raw_max)):
            if not low <= raw <= high:
                raise ValueError(f"{where}: {name} = {raw} is outside the range of "
                                 f"{raw_type.name} ({low}..{high})")
        self.raw_low = min(self.raw_min, self.raw_max)
        self.raw_high = max(self.raw_min, self.raw_max)

    @property
    def raw_span(self) -> int:
        """raw_max - raw_min (negative for a reversed raw range)."""
        return self.raw_max - self.raw_min

    def clamp_raw(self, raw: int) -> int:
        """raw limited to the raw range."""
        return self.raw_low if raw < self.raw_low else self.raw_high if raw > self.raw_high \
            else raw

    def eng_for(self, raw: float) -> float:
        """The engineering value of a raw value (the inverse line; no clamping)."""
        return self.eng_min + (raw - self.raw_min) * (self.eng_max - self.eng_min) \
            / (self.raw_max - self.raw_min)
