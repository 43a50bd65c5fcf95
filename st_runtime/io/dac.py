"""The D/A converter: an analog output word of the image held as a plant input."""

from __future__ import annotations

from typing import Any, Optional

from ..runtime.image import FieldImage
from .channel import Channel, integer_type
from .scaling import LinearScale


class AnalogOutput(Channel):
    """An analog output card: raw counts at a %Q word → engineering value (SI units).

    The zero-order hold: the PLC task writes its outputs to the field image only at the
    end of its scan (every N plant steps), and the image keeps them in between, so the
    plant, which calls `update(field)` at every plant step, sees a stair step that changes
    only at the task's output instants (the paper's figure 4). The conversion is the line
    raw_min → eng_min, raw_max → eng_max; with `clamp` (the default) a raw value outside
    [raw_min, raw_max] saturates at the end of the range, as a real output stage does.

    Attributes: `raw` and `value`, the raw value last read and the engineering value
    held (None before the first `update`), `scale` the `LinearScale`."""

    direction = "out"

    def __init__(self, address: str, signal: str, eng_min: float, eng_max: float,
                 raw_min: int, raw_max: int, type_name: str = "INT", clamp: bool = True):
        super().__init__(address, signal, type_name)
        raw_type = integer_type(self.where, self.type_name)
        self.scale = LinearScale(self.where, eng_min, eng_max, raw_min, raw_max, raw_type)
        self.clamp = bool(clamp)
        self.raw: Optional[int] = None
        self.value: Optional[float] = None
        self._field: Optional[FieldImage] = None
        self._get: Any = None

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

    def update(self, field: FieldImage) -> dict[str, float]:
        """{signal: value held}: the plant input for the coming plant step."""
        return {self.signal: self.read(field)}

    def drive(self, field: FieldImage, inputs: dict[str, float]) -> None:
        """The value held, into the plant's inputs."""
        inputs[self.signal] = self.read(field)
