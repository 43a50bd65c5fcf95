"""The A/D converter: a plant signal sampled into an analog input word of the image."""

from __future__ import annotations

import math
import random
from typing import Any, Optional

from ..runtime.image import FieldImage, address_bits
from .card_formats import (FORMATS, S7_BITS, S7_NOMINAL, S7_OVERFLOW, S7_UNDERFLOW,
                           STATUS_ERROR, STATUS_UNDERRANGE, line_status, s7_code, s7_status,
                           s7_unit)
from .channel import (Channel, PlantValues, as_finite, as_int, check_dt, check_word_address,
                      integer_type)
from .scaling import LinearScale

_floor = math.floor    # bound once: every A/D converts at every plant step


class NotANumber(ValueError):
    """An input channel given a value it has no reading for (the plant diverged): an A/D
    converter NaN, an encoder an infinite position; `where` names the channel and its
    signal, `value` what it was given."""

    def __init__(self, where: str, value: str = "NaN"):
        super().__init__(f"{where}: cannot convert: the engineering value is {value}")
        self.where = where
        self.value = value


class AnalogInput(Channel):
    """An analog input card: engineering value (SI units) → raw counts at an %I word.

    Conversion, in this order: optional first-order input filter (time constant
    `filter_tau` s, run at every plant step), optional Gaussian noise (standard deviation
    `noise_std` in engineering units, drawn at each sample from `rng`, else from
    `random.Random(seed)`), the line eng_min → raw_min, eng_max → raw_max, quantisation to
    the converter's resolution, clamping to [raw_min, raw_max].

    Resolution: with `bits`, the converter has 2**bits codes spread over the raw range,
    one step being (raw_max - raw_min) / (2**bits - 1) counts, each code rounded to the
    nearest count (a 12-bit converter on 0..32767 steps by about 8 counts); without
    `bits`, the step is one count. Rounding is to the nearest step, halves upward.

    Sampling: `sample(field)` is called at the sample instants of the task that reads the
    input, every N plant steps (the paper's discrete-time sampler, N = 5 for its 50 ms
    control task on a 10 ms plant step); between samples the image keeps the last sample.
    `plant_step(values, dt)` must run before the first sample: the first call sets the
    filter to the plant's value (the plant starts settled), so call it with dt = 0 for the
    initial signals. The filter's update is exact for a value held over the step:
    y += (1 - exp(-dt/tau)) * (u - y).

    Value formats (`format`, see card_formats.py for the thresholds and their sources):
    'linear' (the default) is the line above, clamped to the raw range, which must be
    given. 'siemens' is the S7 analog value representation: the engineering range maps
    onto 0..27648 (raw_min and raw_max are left out, or 0 and 27648), the value is not
    clamped there but runs into the overrange (to 32511) and the underrange (to -4864),
    beyond which the card reports 32767 (overflow) and -32768 (underflow); the raw type
    must hold -32768..32767 (INT). `bits` is then the module's resolution in bits + sign,
    8..15 (the S7 modules' own figure: 12 steps by 8 units, 15 by one).

    Status word (`status`, an %IW address): at each sample the card also writes the
    status word of a Beckhoff analog input channel there: Underrange (bit 0) or
    Overrange (bit 1) together with Error (bit 6) when the linear value was clamped at
    the range's start or end, or when the Siemens value is the underflow or overflow
    code; Error alone on a card fault.

    Faults (`set_faults`, what a scenario's channel action sets): a wire break (the loop
    current lost: the card reads what it reads at 0 mA of a 4..20 mA loop, raw_min with
    Underrange and Error in the linear format, the underflow code in the Siemens one)
    and a card fault (the value frozen at the last sample, Error set). The input filter
    keeps following the plant signal meanwhile.

    Attributes: `value` the converter's input (filtered, engineering units; None before
    the first plant step), `raw` the last sample written (None before the first),
    `status_word` the last status word written (None without `status`), `wire_break`
    and `card_fault` the faults, `scale` the `LinearScale`, `rng` the noise generator."""

    direction = "in"

    def __init__(self, address: str, signal: str, eng_min: float, eng_max: float,
                 raw_min: Optional[int] = None, raw_max: Optional[int] = None,
                 bits: Optional[int] = None, type_name: str = "INT", noise_std: float = 0.0,
                 filter_tau: float = 0.0, seed: Any = 0, rng: Optional[random.Random] = None,
                 format: str = "linear", status: Optional[str] = None):
        super().__init__(address, signal, type_name)
        raw_type = integer_type(self.where, self.type_name)
        if format not in FORMATS:
            raise ValueError(f"{self.where}: format must be \"linear\" or \"siemens\" (the "
                             f"S7 analog value representation), not {format!r}")
        self.format = format
        if format == "siemens":
            raw_min, raw_max = self._s7_raw_range(raw_min, raw_max, raw_type)
        elif raw_min is None or raw_max is None:
            raise ValueError(f"{self.where}: the linear format needs the raw range "
                             "(raw_min and raw_max; in a project, raw = [min, max])")
        self.scale = LinearScale(self.where, eng_min, eng_max, raw_min, raw_max, raw_type)
        scale = self.scale
        self._line = (scale.eng_min, scale.eng_max - scale.eng_min, scale.raw_min,
                      scale.raw_span, scale.raw_low, scale.raw_high)
        self.bits = None
        self.levels = None
        self.unit = 1        # the Siemens format's step, in units
        if bits is not None:
            self.bits = as_int(self.where, "bits", bits)
            if format == "siemens":
                if self.bits not in S7_BITS:
                    raise ValueError(f"{self.where}: an S7 module has a resolution of "
                                     f"{S7_BITS.start}..{S7_BITS.stop - 1} bits + sign, "
                                     f"not {bits}")
                self.unit = s7_unit(self.bits)
            else:
                if not 1 <= self.bits <= 64:
                    raise ValueError(f"{self.where}: a converter has 1..64 bits, not {bits}")
                self.levels = (1 << self.bits) - 1
        self.status = None if status is None else self._status_address(status)
        self.noise_std = as_finite(self.where, "noise_std", noise_std)
        if self.noise_std < 0.0:
            raise ValueError(f"{self.where}: noise_std must not be negative, "
                             f"not {noise_std!r}")
        self.filter_tau = as_finite(self.where, "filter_tau", filter_tau)
        if self.filter_tau < 0.0:
            raise ValueError(f"{self.where}: filter_tau must not be negative, "
                             f"not {filter_tau!r}")
        self.rng = rng if rng is not None else random.Random(seed)
        self.value: Optional[float] = None
        self.raw: Optional[int] = None
        # The plant step is nearly always the same, so exp() runs once, not every step.
        self._alpha_dt: Optional[float] = None
        self._alpha = 1.0
        # Checked once per distinct step and per field image rather than at every step.
        self._dt_checked: Optional[float] = None
        self._field: Optional[FieldImage] = None
        self._put: Any = None
        self.status_word: Optional[int] = None
        self.wire_break = False
        self.card_fault = False
        self._card_field: Optional[FieldImage] = None
        self._card_puts: Any = None
        if format == "siemens":
            # Chosen once rather than tested at every conversion: `sample` calls it.
            self.raw_for = self._s7_raw_for
        self._choose_sampler()

    @property
    def addresses(self) -> tuple[str, ...]:
        """The value's address, then the status word's if the card has one."""
        return (self.address,) if self.status is None else (self.address, self.status)

    @property
    def step(self) -> float:
        """The resolution in raw counts: (raw_max - raw_min) / (2**bits - 1), or 1 (the
        Siemens format: 2**(15 - bits) units)."""
        if self.levels is None:
            return float(self.unit)
        return abs(self.scale.raw_span) / self.levels

    @property
    def resolution(self) -> float:
        """The resolution in engineering units: one step of the converter."""
        return self.step * abs((self.scale.eng_max - self.scale.eng_min) / self.scale.raw_span)

    @property
    def reading(self) -> Optional[float]:
        """The last sample in engineering units, as the PLC program would scale it."""
        return None if self.raw is None else self.eng_for(self.raw)

    def raw_for(self, value: float) -> int:
        """The raw value the converter gives for an engineering value (no filter, no
        noise): scaled, quantised and clamped. NaN raises ValueError."""
        if value.__class__ is not float:
            value = float(value)
        if value != value:
            # A converter has no reading for NaN: the plant diverged.
            raise NotANumber(self.where)
        # The scale's numbers held in one tuple: every A/D converts at every plant step.
        # Where the value lies on the range, 0..1 (so ±inf saturate):
        eng_min, eng_span, raw_min, span, low, high = self._line
        share = (value - eng_min) / eng_span
        share = 0.0 if share < 0.0 else 1.0 if share > 1.0 else share
        if self.levels is None:
            raw = raw_min + _floor(share * span + 0.5)
        else:
            code = _floor(share * self.levels + 0.5)
            # code * span / levels rounded half up, in exact integer arithmetic.
            raw = raw_min + (2 * code * span + self.levels) // (2 * self.levels)
        return low if raw < low else high if raw > high else raw

    def _s7_raw_for(self, value: float) -> int:
        """`raw_for` of the Siemens format: the S7 code of an engineering value (no
        filter, no noise), quantised to the module's step, into the over- and
        underrange, then the overflow and underflow codes. NaN raises ValueError."""
        if value.__class__ is not float:
            value = float(value)
        if value != value:
            raise NotANumber(self.where)
        eng_min, eng_span = self._line[0], self._line[1]
        return s7_code((value - eng_min) / eng_span, self.unit)

    def status_for(self, value: float, raw: int) -> int:
        """The status word of a sample: `value` the engineering value converted, `raw`
        what it converted to (no fault)."""
        if self.format == "siemens":
            return s7_status(raw)
        eng_min, eng_span = self._line[0], self._line[1]
        return line_status((value - eng_min) / eng_span)

    @property
    def broken_wire_raw(self) -> int:
        """What the card reads with its wire broken (0 mA): raw_min in the linear format,
        below its range; the underflow code in the Siemens one."""
        return S7_UNDERFLOW if self.format == "siemens" else self.scale.raw_min

    def set_faults(self, wire_break: Optional[bool] = None,
                   card_fault: Optional[bool] = None) -> None:
        """Break (True) or mend (False) the wire, fail or restore the card; None leaves
        that fault as it is. The next sample shows it."""
        for name, given in (("wire_break", wire_break), ("card_fault", card_fault)):
            if given is not None:
                if not isinstance(given, bool):
                    raise ValueError(f"{self.where}: {name} is true or false, not {given!r}")
                setattr(self, name, given)
        self._choose_sampler()

    def eng_for(self, raw: float) -> float:
        """The engineering value of a raw value (the inverse line, not clamped)."""
        return self.scale.eng_for(raw)

    def plant_step(self, values: PlantValues, dt: float) -> None:
        """Advance the input filter by one plant step of dt seconds."""
        # The machine passes the bare float; a mapping, an int or a missing signal take
        # the general path.
        value = values if values.__class__ is float else self.value_of(values)
        if dt != self._dt_checked:
            dt = self._dt_checked = check_dt(self.where, dt)
        if self.value is None or self.filter_tau == 0.0:
            self.value = value
            return
        if dt != self._alpha_dt:
            self._alpha = -math.expm1(-dt / self.filter_tau)
            self._alpha_dt = dt
        self.value += self._alpha * (value - self.value)

    def sample(self, field: FieldImage) -> int:
        """Convert the present input and write it to the field image; the raw value."""
        if self.value is None:
            raise RuntimeError(f"{self.where}: sampled before the first plant_step; call "
                               "plant_step with the initial plant signals (dt = 0) first")
        eng = self.value
        if self.noise_std > 0.0:
            eng += self.rng.gauss(0.0, self.noise_std)
        raw = self.raw_for(eng)
        if field is not self._field:     # the address is checked once per field image
            self._put, self._field = field.setter(self.address, self.type_name), field
        self._put(raw)
        self.raw = raw
        return raw

    def _sample_card(self, field: FieldImage) -> int:
        """`sample` of a card with a status word or a fault: the value (the last one on
        a card fault, the 0 mA reading on a broken wire), then the status word."""
        if self.value is None:
            raise RuntimeError(f"{self.where}: sampled before the first plant_step; call "
                               "plant_step with the initial plant signals (dt = 0) first")
        if self.card_fault:
            raw = 0 if self.raw is None else self.raw
            status = STATUS_ERROR
        elif self.wire_break:
            raw = self.broken_wire_raw
            status = STATUS_UNDERRANGE | STATUS_ERROR
        else:
            eng = self.value
            if self.noise_std > 0.0:
                eng += self.rng.gauss(0.0, self.noise_std)
            raw = self.raw_for(eng)
            status = self.status_for(eng, raw)
        if field is not self._card_field:     # the addresses are checked once per image
            self._card_puts = (field.setter(self.address, self.type_name),
                               None if self.status is None
                               else field.setter(self.status, "WORD"))
            self._card_field = field
        put_value, put_status = self._card_puts
        put_value(raw)
        self.raw = raw
        if put_status is not None:
            put_status(status)
            self.status_word = status
        return raw

    def _choose_sampler(self) -> None:
        """`sample` for the card as it is now: a card with a status word or a fault
        samples by `_sample_card`, a plain one by the class's own `sample`, which then
        tests for neither (every A/D converts at every plant step)."""
        if self.status is None and not self.wire_break and not self.card_fault:
            # Deleted blindly: looking into `__dict__` first would make CPython give the
            # object a real dict, and every attribute read of the hot path slower.
            try:
                del self.sample
            except AttributeError:     # (the class's own already)
                pass
        else:
            self.sample = self._sample_card

    def _s7_raw_range(self, raw_min: Any, raw_max: Any, raw_type: Any) -> tuple[int, int]:
        """The Siemens format's raw range, 0..27648: the raw key left out, or that range;
        ValueError for another range or a raw type that cannot hold the codes."""
        low, high = raw_type.range
        if low > S7_UNDERFLOW or high < S7_OVERFLOW:
            raise ValueError(f"{self.where}: the Siemens format's codes run from "
                             f"{S7_UNDERFLOW} to {S7_OVERFLOW}: the raw value must be INT "
                             f"(or DINT, LINT), not {raw_type.name}")
        if raw_min is None and raw_max is None:
            return 0, S7_NOMINAL
        given = (raw_min, raw_max)
        if None not in given and (as_int(self.where, "raw_min", raw_min),
                                  as_int(self.where, "raw_max", raw_max)) == (0, S7_NOMINAL):
            return 0, S7_NOMINAL
        raise ValueError(f"{self.where}: the Siemens format's raw range is 0..{S7_NOMINAL} "
                         f"(the nominal range; leave raw out), not {list(given)}")

    def _status_address(self, status: Any) -> str:
        """The status word's address, checked: an %IW word not on the value's bytes."""
        text = check_word_address(self.where, "status", status)
        (_, mine), (_, value) = address_bits(text), address_bits(self.address)
        if mine.start < value.stop and value.start < mine.stop:
            raise ValueError(f"{self.where}: status {text} overlaps the value's address "
                             f"{self.address}")
        return text
