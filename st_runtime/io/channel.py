"""The common shape of the interface models, and the argument checks they share.

A `Channel` couples one plant signal (engineering units, a float) to one address of the
*field* side of the process image (raw values), the side that I/O hardware sees. The
machine keeps a list of channels and drives them all the same way:

- `plant_step(values, dt)` after every plant step, with the plant's signals at the new
  time (a mapping name → value, or just this channel's value) and the step in seconds.
  Input channels update what runs continuously in hardware (an input filter, an encoder's
  count); output channels ignore it. Call it once with dt = 0 before the run to present
  the plant's initial signals.
- `sample(field)` at the sample instants of the task that reads the input: writes the raw
  value into the field image, where it stays until the next sample (the discrete-time
  sampler). Output channels ignore it.
- `update(field) -> dict` at every plant step, before the plant step: the plant inputs
  the output channels drive, {signal: value}. Input channels return {}. The machine
  calls it through `drive(field, inputs)`, which stores them into the plant's inputs.

All changes therefore happen at plant steps, as DESIGN.md asks. `direction` is 'in' or
'out'; an input must be at an %I address, an output at a %Q address (never %M).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any, Union

from ..runtime.image import SIZE_BITS, FieldImage, format_address, parse_address
from ..semantics.types import ELEMENTARY, Elementary

PlantValues = Union[Mapping[str, Any], float, int, bool]
"""What `plant_step` takes: the plant's signals by name, or this channel's value alone."""

_AREA_OF_DIRECTION = {"in": "I", "out": "Q"}
_NOUN_OF_DIRECTION = {"in": "an input", "out": "an output"}
_SIZE_OF_BITS = {bits: size for size, bits in SIZE_BITS.items()}


class Channel:
    """One plant signal coupled to one address of the field image.

    Subclasses set `direction` ('in' or 'out') and override the methods they need; the
    defaults do nothing (`update` returns no plant inputs). `address` is the normalised
    address text ('%IW0'), `type_name` the elementary type of the raw value there."""

    direction: str = ""

    def __init__(self, address: str, signal: str, type_name: str):
        self.signal = _check_signal(signal, address)
        self.address, self.type_name = _check_address(address, self.signal, self.direction,
                                                      type_name)

    @property
    def where(self) -> str:
        """'%IW0 (signal 'p')': how messages name this channel."""
        return f"{self.address} (signal '{self.signal}')"

    @property
    def addresses(self) -> tuple[str, ...]:
        """Every address of the field image this channel writes or reads: its own, and
        an analog input card's status word."""
        return (self.address,)

    def plant_step(self, values: PlantValues, dt: float) -> None:
        """Follow the plant through one step of dt seconds (inputs only)."""

    def sample(self, field: FieldImage) -> Any:
        """Write the sampled raw value into the field image (inputs only)."""
        return None

    def update(self, field: FieldImage) -> dict[str, float]:
        """The plant inputs this channel drives now, {signal: value} (outputs only)."""
        return {}

    def drive(self, field: FieldImage, inputs: dict[str, float]) -> None:
        """Put the plant inputs of `update` into `inputs` (what the machine calls at
        every plant step; a channel may do it without building the dict)."""
        inputs.update(self.update(field))

    def check(self, field: FieldImage) -> None:
        """Raise ValueError, naming the channel, if one of its addresses is outside the
        image."""
        try:
            for address in self.addresses:
                field.read_address(address)
        except ValueError as exc:
            raise ValueError(f"{self.where}: {exc}") from None

    def value_of(self, values: PlantValues) -> float:
        """This channel's signal as a float, from a mapping of signals or a bare number."""
        if isinstance(values, Mapping):
            try:
                values = values[self.signal]
            except KeyError:
                raise KeyError(f"the plant has no signal '{self.signal}' "
                               f"(needed by {self.address})") from None
        try:
            return float(values)
        except (TypeError, ValueError):
            raise ValueError(f"{self.where}: the plant value {values!r} is not a "
                             "number") from None

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.address!r}, {self.signal!r})"


# ---------------------------------------------------------------- argument checks


def _check_signal(signal: Any, address: Any) -> str:
    if not isinstance(signal, str) or not signal.strip():
        raise ValueError(f"{address}: the signal name must be a non-empty string, "
                         f"not {signal!r}")
    return signal.strip()


def _check_address(address: Any, signal: str, direction: str,
                   type_name: str) -> tuple[str, str]:
    """The normalised address text and type name; ValueError naming both on a mismatch."""
    if not isinstance(address, str):
        raise ValueError(f"signal '{signal}': the address must be text such as '%IW0', "
                         f"not {address!r}")
    try:
        area, size, parts = parse_address(address)
    except ValueError as exc:
        raise ValueError(f"signal '{signal}': {exc}") from None
    text = format_address(area, size, parts)
    where = f"{text} (signal '{signal}')"
    wanted = _AREA_OF_DIRECTION[direction]
    if area != wanted:
        raise ValueError(f"{where}: {_NOUN_OF_DIRECTION[direction]} channel must be at a "
                         f"%{wanted} address, not %{area}")
    elementary = ELEMENTARY.get(str(type_name).upper())
    if elementary is None or elementary.category not in ("bool", "signed", "unsigned",
                                                         "bits"):
        raise ValueError(f"{where}: the raw value must be BOOL or an integer type "
                         f"(INT, UINT, WORD, DINT, ...), not {type_name}")
    if elementary.bits != SIZE_BITS[size]:
        example = _example_address(area, elementary, parts)
        unit = "bit" if elementary.bits == 1 else "bits"
        raise ValueError(f"{where}: {elementary.name} is {elementary.bits} {unit} wide but "
                         f"{text} is a {SIZE_BITS[size]}-bit address; write e.g. {example}")
    return text, elementary.name


def _example_address(area: str, elementary: Elementary, parts: tuple[int, ...]) -> str:
    size = _SIZE_OF_BITS[elementary.bits]
    return format_address(area, size, (parts[0], 0) if size == "X" else (parts[0],))


def check_word_address(where: str, key: str, address: Any) -> str:
    """The normalised text of the %IW address that argument `key` gives (a WORD of the
    input image, such as a card's status word); ValueError naming the channel and the key
    for anything else."""
    if isinstance(address, str):
        try:
            area, size, parts = parse_address(address)
        except ValueError as exc:
            raise ValueError(f"{where}: {key}: {exc}") from None
        if area == "I" and size == "W":
            return format_address(area, size, parts)
    raise ValueError(f"{where}: {key} must be an %IW address (a WORD of the input image, "
                     f"e.g. '%IW10'), not {address!r}")


def integer_type(where: str, type_name: str, kinds: tuple[str, ...] = ("signed", "unsigned",
                                                                       "bits")) -> Elementary:
    """The elementary type of an integral raw value; ValueError if it is not one."""
    elementary = ELEMENTARY[type_name]
    if elementary.category not in kinds:
        raise ValueError(f"{where}: the raw value must be an integer type (INT, UINT, "
                         f"WORD, DINT, ...), not {type_name}")
    return elementary


def as_int(where: str, name: str, value: Any) -> int:
    """An integral argument (an int, or a float with an integer value) as int."""
    if isinstance(value, bool):
        raise ValueError(f"{where}: {name} must be an integer, not {value!r}")
    if isinstance(value, int):
        return value
    if isinstance(value, float) and value.is_integer():
        return int(value)
    raise ValueError(f"{where}: {name} must be an integer, not {value!r}")


def as_finite(where: str, name: str, value: Any) -> float:
    """A finite real argument as float."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{where}: {name} must be a number, not {value!r}") from None
    if not math.isfinite(number):
        raise ValueError(f"{where}: {name} must be finite, not {value!r}")
    return number


def check_dt(where: str, dt: Any) -> float:
    """A plant step in seconds: finite and not negative."""
    step = as_finite(where, "the step dt", dt)
    if step < 0.0:
        raise ValueError(f"{where}: the step dt must not be negative, not {dt!r}")
    return step


class ChannelWrapper(Channel):
    """A channel that stands for another one (a delay, a failed module): it takes the
    wrapped channel's signal, address and type, and reads what it lacks (raw, value,
    eng_for, ...) from it, so it can stand in for it in a trace."""

    def __init__(self, channel: Channel, direction: str):
        if not isinstance(channel, Channel) or channel.direction != direction:
            noun = "an input" if direction == "in" else "an output"
            raise ValueError(f"{type(self).__name__} wraps {noun} channel, not {channel!r}")
        self.channel = channel
        self.signal = channel.signal
        self.address = channel.address
        self.type_name = channel.type_name

    @property
    def addresses(self) -> tuple[str, ...]:
        """The wrapped channel's addresses."""
        return self.channel.addresses

    def check(self, field: FieldImage) -> None:
        """Check the wrapped channel's addresses."""
        self.channel.check(field)

    def __getattr__(self, name: str) -> Any:
        # Only reached for names this object lacks.
        if name == "channel":
            raise AttributeError(name)
        return getattr(self.channel, name)
