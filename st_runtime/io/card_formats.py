"""What an analog input card reports besides the line: the Siemens S7 value format and
the bits of a card's status word.

The S7 analog value representation, for the current ranges 0..20 mA and 4..20 mA
(SIMATIC S7-300 Module data, "Representation of analog values in the 0 mA to 20 mA and
4 mA to 20 mA current measuring ranges"; S7-400 Module data, "Analog value representation
in current measuring ranges 4 to 20 mA"): the nominal range is 0..27648 (6C00h), the
overrange runs from 27649 to 32511 (7EFFh, 117.589 %: 22.81 mA of 4..20 mA) and the
module reports 32767 (7FFFh, overflow) above it; the underrange runs from -1 to -4864
(ED00h, -17.593 %: 1.185 mA) and the module reports -32768 (8000h, underflow) below it.
A module of less than 15 bits + sign stores its value left-justified: the unused low bits
are 0, so a 12-bit + sign module steps by 8 units (S7-300 Module data, "Supported analog
value resolutions").

The status word is the one of a Beckhoff EL30xx/EL31xx analog input channel (Beckhoff
InfoSys, the terminals' process data, "AI Inputs" 0x60n0, and the EL30xx chapter
"Underrange/overrange of the measuring range"): bit 0 Underrange, bit 1 Overrange,
bit 6 Error, which the terminal sets together with either of them and on a failure of
the measurement. The other bits (limits, TxPDO state and toggle) stay 0 here.
"""

from __future__ import annotations

import math

FORMATS = ("linear", "siemens")
"""The value formats of `AnalogInput`: the line through the raw range, or the S7 one."""

S7_NOMINAL = 27648            # 6C00h: 100 % of the range
S7_OVERRANGE_TOP = 32511      # 7EFFh: 117.589 %, the last code of the overrange
S7_OVERFLOW = 32767           # 7FFFh: above the overrange
S7_UNDERRANGE_BOTTOM = -4864  # ED00h: -17.593 %, the last code of the underrange
S7_UNDERFLOW = -32768         # 8000h: below the underrange
S7_BITS = range(8, 16)
"""The resolutions of S7 analog modules, in bits + sign (15: a step of one unit)."""

STATUS_UNDERRANGE = 1 << 0
STATUS_OVERRANGE = 1 << 1
STATUS_ERROR = 1 << 6

_floor = math.floor


def s7_unit(bits: int) -> int:
    """The step of an S7 module of `bits` bits + sign, in units (12 → 8, 15 → 1)."""
    return 1 << (15 - bits)


def s7_code(share: float, unit: int = 1) -> int:
    """The S7 code of a signal at `share` of its range (0 at the range's start, 1 at its
    end): share × 27648 rounded to the nearest multiple of `unit` (halves upward); above
    the overrange the overflow code, below the underrange the underflow code."""
    # Far outside both regions (so ±inf never reaches floor):
    if share > 2.0:
        return S7_OVERFLOW
    if share < -1.0:
        return S7_UNDERFLOW
    if unit == 1:
        code = _floor(share * S7_NOMINAL + 0.5)
    else:
        code = unit * _floor(share * S7_NOMINAL / unit + 0.5)
    if code > S7_OVERRANGE_TOP:
        return S7_OVERFLOW
    if code < S7_UNDERRANGE_BOTTOM:
        return S7_UNDERFLOW
    return code


def s7_status(code: int) -> int:
    """The status word of an S7 code: Underrange and Error on the underflow code,
    Overrange and Error on the overflow code, else 0 (the over- and underrange regions
    are measured values)."""
    if code == S7_UNDERFLOW:
        return STATUS_UNDERRANGE | STATUS_ERROR
    if code == S7_OVERFLOW:
        return STATUS_OVERRANGE | STATUS_ERROR
    return 0


def line_status(share: float) -> int:
    """The status word of the linear format for a signal at `share` of its range:
    Underrange and Error before the range's start (the value clamped to raw_min),
    Overrange and Error past its end (clamped to raw_max), else 0."""
    if share < 0.0:
        return STATUS_UNDERRANGE | STATUS_ERROR
    if share > 1.0:
        return STATUS_OVERRANGE | STATUS_ERROR
    return 0
