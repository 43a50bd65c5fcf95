"""Values of ST literals, from the text the lexer kept.

Each function raises `LiteralError` with a user-facing reason when the text is malformed;
the AST builder turns that into an E007 diagnostic at the literal.
"""

from __future__ import annotations

import datetime as _dt
import re
from fractions import Fraction


class LiteralError(ValueError):
    """A malformed literal; the message says what is wrong."""


NS_PER = {"d": 86_400 * 10**9, "h": 3_600 * 10**9, "m": 60 * 10**9, "s": 10**9,
          "ms": 10**6, "us": 10**3, "ns": 1}

_DURATION_PART = re.compile(r"([0-9][0-9_]*(?:\.[0-9_]+)?)(ms|us|ns|d|h|m|s)", re.IGNORECASE)
_DIGITS = {2: "01", 8: "01234567", 10: "0123456789", 16: "0123456789abcdef"}


def integer_value(text: str) -> int:
    """`42`, `-1_000`, `16#FF`, `2#1010_0101`, `8#17` → int."""
    sign = 1
    body = text
    if body[:1] in "+-":
        sign = -1 if body[0] == "-" else 1
        body = body[1:]
    base = 10
    if "#" in body:
        base_text, body = body.split("#", 1)
        base = int(base_text) if len(base_text) <= 2 else 0
        if base not in _DIGITS:
            raise LiteralError(f"base {base} is not one of 2, 8, 10, 16")
    digits = body.replace("_", "").lower()
    if not digits:
        raise LiteralError(f"'{shown_literal(text)}' has no digits")
    allowed = _DIGITS[base]
    bad = next((c for c in digits if c not in allowed), None)
    if bad is not None:
        raise LiteralError(f"digit '{bad}' is not allowed in a base-{base} literal")
    if body.startswith("_") or body.endswith("_") or "__" in body:
        raise LiteralError(f"'{shown_literal(text)}': underscores may only stand between digits")
    significant = digits.lstrip("0")
    if len(significant) > _MAX_DIGITS:
        # Far beyond any integer type (ULINT: 20 decimal digits), and beyond what Python
        # converts from decimal text without a limit raised.
        raise LiteralError(f"'{shown_literal(text)}' has {len(significant)} digits: beyond the "
                           "range of every integer type (LINT and ULINT hold up to 20)")
    return sign * int(significant or "0", base)


_MAX_DIGITS = 200
"""The longest integer literal read (in significant digits); a longer one is E007."""


def shown_literal(text: str, limit: int = 40) -> str:
    """A literal's text for a message: a long one cut in the middle."""
    return text if len(text) <= limit else f"{text[:20]}...{text[-12:]}"


def real_value(text: str) -> float:
    """`1.5`, `-2.0E3`, `1_000.5` → float."""
    try:
        return float(text.replace("_", ""))
    except ValueError:
        raise LiteralError(f"'{text}' is not a real number") from None


def duration_ns(text: str) -> int:
    """`T#1h2m3s4ms`, `TIME#-1.5s`, `LTIME#5ns` → signed nanoseconds."""
    body = text.split("#", 1)[1]
    sign = 1
    if body[:1] in "+-":
        sign = -1 if body[0] == "-" else 1
        body = body[1:]
    body_clean = body.lower()
    pos = 0
    total = Fraction(0)
    seen: list[str] = []
    order = ["d", "h", "m", "s", "ms", "us", "ns"]
    while pos < len(body_clean):
        if body_clean[pos] == "_":
            pos += 1
            continue
        m = _DURATION_PART.match(body_clean, pos)
        if not m:
            raise LiteralError(f"'{shown_literal(text)}': expected a number with a unit d, h, m, s, ms, "
                               f"us or ns at '{shown_literal(body[pos:])}'")
        number, unit = m.group(1).replace("_", ""), m.group(2)
        if len(number.lstrip("0")) > _MAX_DIGITS:
            raise LiteralError(f"'{shown_literal(text)}': {len(number)} digits is beyond the range "
                               "of LTIME (about 106,751 days)")
        if seen and order.index(unit) <= order.index(seen[-1]):
            raise LiteralError(f"'{shown_literal(text)}': units must go from largest to smallest, "
                               "each once")
        seen.append(unit)
        total += Fraction(number) * NS_PER[unit]
        pos = m.end()
    if not seen:
        raise LiteralError(f"'{shown_literal(text)}' has no duration")
    return sign * int(total)


def date_value(text: str) -> _dt.date:
    """`D#2024-01-31` → date."""
    body = text.split("#", 1)[1].replace("_", "")
    m = re.fullmatch(r"(\d{4})-(\d{1,2})-(\d{1,2})", body)
    if not m:
        raise LiteralError(f"'{text}': a date is written YYYY-MM-DD")
    try:
        return _dt.date(int(m[1]), int(m[2]), int(m[3]))
    except ValueError as exc:
        raise LiteralError(f"'{text}': {exc}") from None


def time_of_day_ns(text: str) -> int:
    """`TOD#12:30:15.5` → nanoseconds since midnight."""
    return _tod_ns(text, text.split("#", 1)[1])


def _tod_ns(text: str, body: str) -> int:
    m = re.fullmatch(r"(\d{1,2}):(\d{1,2})(?::(\d{1,2})(\.\d+)?)?", body.replace("_", ""))
    if not m:
        raise LiteralError(f"'{text}': a time of day is written HH:MM:SS[.fff]")
    h, mi, s = int(m[1]), int(m[2]), int(m[3] or 0)
    if h > 23 or mi > 59 or s > 59:
        raise LiteralError(f"'{text}': hour, minute or second out of range")
    frac = Fraction(m[4]) if m[4] else Fraction(0)
    return int(((h * 60 + mi) * 60 + s + frac) * 10**9)


def date_and_time_ns(text: str) -> tuple[_dt.date, int]:
    """`DT#2024-01-31-12:30:00` → (date, nanoseconds since midnight)."""
    body = text.split("#", 1)[1]
    m = re.fullmatch(r"(\d{4}-\d{1,2}-\d{1,2})-(.+)", body)
    if not m:
        raise LiteralError(f"'{text}': a date and time is written YYYY-MM-DD-HH:MM:SS")
    date = date_value("D#" + m[1])
    return date, _tod_ns(text, m[2])


def datetime_kind(text: str) -> str:
    """The elementary type of a date/time literal: DATE, TOD, DT (or their L variants)."""
    prefix = text.split("#", 1)[0].upper()
    return {"D": "DATE", "DATE": "DATE", "LD": "LDATE", "LDATE": "LDATE",
            "TOD": "TOD", "TIME_OF_DAY": "TOD", "LTOD": "LTOD", "LTIME_OF_DAY": "LTOD",
            "DT": "DT", "DATE_AND_TIME": "DT", "LDT": "LDT", "LDATE_AND_TIME": "LDT"}[prefix]


def duration_kind(text: str) -> str:
    """TIME or LTIME, from the literal's prefix."""
    return "LTIME" if text.split("#", 1)[0].upper() in ("LT", "LTIME") else "TIME"


def duration_value(text: str) -> int:
    """A duration literal as its type holds it: TIME in milliseconds (truncated toward
    zero), a signed 32-bit count; LTIME in nanoseconds, signed 64-bit. A value outside
    raises LiteralError (it would wrap, as `SINT#300` would)."""
    ns = duration_ns(text)
    if duration_kind(text) == "LTIME":
        value, bits = ns, 64
    else:
        value, bits = (abs(ns) // 1_000_000) * (1 if ns >= 0 else -1), 32
    if not -(1 << (bits - 1)) <= value < (1 << (bits - 1)):
        kind = duration_kind(text)
        bounds = "T#-24d20h31m23s648ms to T#24d20h31m23s647ms" if kind == "TIME" else \
            "LTIME#-106751d23h47m16s854ms775us808ns to LTIME#106751d23h47m16s854ms775us807ns"
        raise LiteralError(f"'{text}' is outside the range of {kind} ({bounds})")
    return value


def check_datetime(text: str) -> None:
    """Validate a DATE, TOD or DT literal (raises LiteralError)."""
    kind = datetime_kind(text)
    if kind in ("DATE", "LDATE"):
        date_value(text)
    elif kind in ("TOD", "LTOD"):
        time_of_day_ns(text)
    else:
        date_and_time_ns(text)


_ESCAPES = {"$": "$", "'": "'", '"': '"', "L": "\n", "N": "\n", "P": "\f", "R": "\r", "T": "\t"}


def string_value(text: str) -> str:
    """`'it$'s$N'` → the string it denotes; `"..."` literals take `$hhhh` escapes."""
    wide = text[0] == '"'
    body = text[1:-1]
    hex_len = 4 if wide else 2
    out: list[str] = []
    i = 0
    while i < len(body):
        c = body[i]
        if c != "$":
            out.append(c)
            i += 1
            continue
        nxt = body[i + 1: i + 2]
        if nxt.upper() in _ESCAPES:
            out.append(_ESCAPES[nxt.upper()])
            i += 2
            continue
        code = body[i + 1: i + 1 + hex_len]
        if len(code) == hex_len and all(ch in "0123456789abcdefABCDEF" for ch in code):
            out.append(chr(int(code, 16)))
            i += 1 + hex_len
            continue
        raise LiteralError(f"'${nxt}' is not an escape; use $$, $', $\", $L, $N, $P, $R, $T "
                           f"or ${'h' * hex_len}")
    return "".join(out)


_SHORT_ESCAPES = {"\n": "$N", "\f": "$P", "\r": "$R", "\t": "$T"}
# The C0 and C1 control characters and DEL, and what XML 1.0 cannot hold at all.
_UNPRINTABLE = re.compile("[\x00-\x1f\x7f-\x9f\ud800-\udfff\ufffe\uffff]")


def escape_controls(text: str) -> str:
    """`text` with its control characters written as ST escapes (`$N`, `$R`, `$T`, `$P`,
    else `$hh`, or `$hhhh` above 16#FF), so that a report shows them and XML can hold
    them; every other character, `$` included, is kept as it is."""
    def escape(match: re.Match) -> str:
        c = match[0]
        return _SHORT_ESCAPES.get(c) or (f"${ord(c):02X}" if ord(c) < 0x100 else f"${ord(c):04X}")
    return _UNPRINTABLE.sub(escape, text)


def string_literal(value: str) -> str:
    """A STRING value as the ST literal that denotes it: `it's` + BEL → `'it$'s$07'`."""
    return "'" + escape_controls(value.replace("$", "$$").replace("'", "$'")) + "'"
