"""The D/A converter: an analog output word of the image held as a plant input, and the
value the card outputs while the PLC is not running (its fallback)."""

from __future__ import annotations

from typing import Any, Optional, Union

from ..runtime.image import FieldImage
from .channel import Channel, as_finite, integer_type
from .scaling import LinearScale

HOLD = "hold"
"""`fallback = "hold"`: the card keeps the last value it was given."""


class AnalogOutput(Channel):
    """An analog output card: raw counts at a %Q word → engineering value (SI units).

    The zero-order hold: the PLC task writes its outputs to the field image only at the
    end of its scan (every N plant steps), and the image keeps them in between, so the
    plant, which calls `update(field)` at every plant step, sees a stair step that changes
    only at the task's output instants (the paper's figure 4). The conversion is the line
    raw_min → eng_min, raw_max → eng_max; with `clamp` (the default) a raw value outside
    [raw_min, raw_max] saturates at the end of the range, as a real output stage does.

    `fallback` is what the card outputs while the PLC is not running (in STOP, off, or
    restarting: its fieldbus watchdog's substitute value): an engineering value, "hold"
    (the last value it was given), or None, a de-energised card: the engineering value
    of raw 0 (saturated at the range's end with `clamp`). `fail_safe` and `release`
    switch it on and off.

    Attributes: `raw` and `value`, the raw value last read and the engineering value
    held (None before the first `update`), `scale` the `LinearScale`."""

    direction = "out"

    def __init__(self, address: str, signal: str, eng_min: float, eng_max: float,
                 raw_min: int, raw_max: int, type_name: str = "INT", clamp: bool = True,
                 fallback: Union[float, str, None] = None):
        super().__init__(address, signal, type_name)
        raw_type = integer_type(self.where, self.type_name)
        self.scale = LinearScale(self.where, eng_min, eng_max, raw_min, raw_max, raw_type)
        self.clamp = bool(clamp)
        self.fallback = self._checked_fallback(fallback)
        self.raw: Optional[int] = None
        self.value: Optional[float] = None
        self.failed_safe = False
        self._field: Optional[FieldImage] = None
        self._get: Any = None

    def _checked_fallback(self, fallback: Any) -> Union[float, str, None]:
        """None, "hold", or a finite number the card can output (inside the range when
        it clamps); ValueError naming the channel otherwise."""
        if fallback is None or fallback == HOLD:
            return fallback
        if isinstance(fallback, (bool, str)):
            raise ValueError(f"{self.where}: fallback is a number (the engineering value "
                             f"the card outputs while the PLC is not running) or \"hold\", "
                             f"not {fallback!r}")
        value = as_finite(self.where, "fallback", fallback)
        low, high = sorted((self.scale.eng_min, self.scale.eng_max))
        if self.clamp and not low <= value <= high:
            raise ValueError(f"{self.where}: fallback = {value!r} is outside the range the "
                             f"card outputs ({low!r} to {high!r})")
        return value

    def eng_for(self, raw: float) -> float:
        """The output for a raw value: the line, saturated at the range ends if `clamp`."""
        if self.clamp:
            raw = self.scale.clamp_raw(raw)
        return self.scale.eng_for(raw)

    def read(self, field: FieldImage) -> float:
        """The value held at the output now, in engineering units."""
        if field is not self._field:     # the address is checked once per field image
            self._get, self._field = field.output_getter(self.address, self.type_name), field
        raw = self._get()
        if raw != self.raw:
            self.raw = raw
            self.value = self.eng_for(raw)
        return self.value

    def fallback_value(self, field: FieldImage) -> float:
        """What the card outputs once the PLC stops now: the fallback value, the value it
        holds (the image's, as the PLC last wrote it), or that of raw 0."""
        if self.fallback == HOLD:
            return self.read(field)
        if self.fallback is None:
            return self.eng_for(0)
        return self.fallback

    def fail_safe(self, field: FieldImage) -> None:
        """The PLC stops: the card outputs its fallback until `release` (what it reads
        then, `read` returns; the trace's `eng.` column shows it)."""
        if self.failed_safe:
            return
        value = self.fallback_value(field)
        self.value = value
        # An attribute of the instance stands for the method until `release`: the plant
        # step calls `read` as always, and a running PLC pays nothing for the fallback.
        self.read = lambda field: value      # type: ignore[method-assign]
        self.failed_safe = True

    def release(self) -> None:
        """The PLC writes the output again: the card follows the image from its next
        read on."""
        if self.failed_safe:
            del self.read
            self.raw = None        # the next read converts the image's value anew
            self.failed_safe = False

    def update(self, field: FieldImage) -> dict[str, float]:
        """{signal: value held}: the plant input for the coming plant step."""
        return {self.signal: self.read(field)}

    def drive(self, field: FieldImage, inputs: dict[str, float]) -> None:
        """The value held, into the plant's inputs."""
        inputs[self.signal] = self.read(field)
