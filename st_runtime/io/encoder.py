"""The encoder input: a speed integrated into a wrapping position counter."""

from __future__ import annotations

import math
from typing import Optional

from ..runtime.image import FieldImage
from .adc import NotANumber
from .channel import Channel, PlantValues, as_finite, as_int, check_dt, integer_type


class Encoder(Channel):
    """An incremental encoder and its counter card, at an %I word.

    `plant_step(values, dt)` integrates the speed signal (units/s, e.g. m/s of web or
    rad/s of a shaft) into `position` (units) with the trapezoidal rule between the speeds
    of consecutive plant steps (exact for a speed that is linear over the step).
    `sample(field)` writes the counter at the reading task's sample instants, like an A/D:
    the count is position × counts_per_unit rounded to the nearest count (an encoder's
    zero is arbitrary, so this only shifts the edges by half a count, and it keeps a
    position of exactly n counts from reading n - 1 through float round-off), taken modulo
    2**bits. A counter as wide as a signed type wraps in two's complement (INT: 32767 →
    -32768); a narrower one counts 0..2**bits - 1. A negative counts_per_unit counts down.

    Attributes: `position` (units), `speed` (the last speed seen; None before the first
    plant step), `raw` (the last sample written)."""

    direction = "in"

    def __init__(self, address: str, signal: str, counts_per_unit: float, bits: int = 16,
                 type_name: str = "UINT", position: float = 0.0):
        super().__init__(address, signal, type_name)
        raw_type = integer_type(self.where, self.type_name)
        self.counts_per_unit = as_finite(self.where, "counts_per_unit", counts_per_unit)
        if self.counts_per_unit == 0.0:
            raise ValueError(f"{self.where}: counts_per_unit must not be 0")
        self.bits = as_int(self.where, "bits", bits)
        if not 1 <= self.bits <= raw_type.bits:
            raise ValueError(f"{self.where}: a {raw_type.name} counter has 1.."
                             f"{raw_type.bits} bits, not {bits}")
        self.modulus = 1 << self.bits
        self._two_complement = raw_type.category == "signed" and self.bits == raw_type.bits
        self.position = as_finite(self.where, "position", position)
        self.speed: Optional[float] = None
        self.raw: Optional[int] = None

    @property
    def count(self) -> int:
        """The position in counts, not wrapped."""
        return self._count(self.position)

    def raw_for(self, position: float) -> int:
        """The counter value at a position (units)."""
        count = self._count(position) % self.modulus
        if self._two_complement and count >= self.modulus >> 1:
            count -= self.modulus
        return count

    def difference(self, new_raw: int, old_raw: int) -> int:
        """The counts moved between two counter values, taking one wrap into account (as
        the PLC program computes it): the signed difference modulo 2**bits."""
        delta = (new_raw - old_raw) % self.modulus
        return delta - self.modulus if delta >= self.modulus >> 1 else delta

    def plant_step(self, values: PlantValues, dt: float) -> None:
        """Integrate the speed over one plant step of dt seconds."""
        speed = self.value_of(values)
        dt = check_dt(self.where, dt)
        previous = speed if self.speed is None else self.speed
        self.position += 0.5 * (previous + speed) * dt
        self.speed = speed

    def sample(self, field: FieldImage) -> int:
        """Write the counter to the field image; the raw value."""
        raw = self.raw_for(self.position)
        field.set_input(self.address, raw, self.type_name)
        self.raw = raw
        return raw

    def _count(self, position: float) -> int:
        counts = position * self.counts_per_unit
        if not math.isfinite(counts):
            raise NotANumber(self.where, repr(position))
        return math.floor(counts + 0.5)
