"""Bit-exact numerics (issue 19): one test per defect the issue reports, with its values.

REAL is IEEE single precision as the PLC's FPU computes it: every operation and every
standard function's REAL result rounds to single precision, and a function input is a
store into its type (DESIGN.md, "Semantics"). The expected values come from the issue
(its independent compiler and the FPU rule) and are recomputed here with numpy.float32,
an independent single-precision implementation.
"""

from __future__ import annotations

import math
import struct
from typing import Any

import numpy as np
import pytest

from st_runtime.runtime.program import LoadError, load

FLT_MAX = float(np.finfo(np.float32).max)


def run(tmp_path, decls: str, body: str, cycles: int = 1) -> Any:
    """Load `PROGRAM Main VAR decls END_VAR body END_PROGRAM`, run `cycles` scans, and
    return the program instance (read variables with `.read(name)`)."""
    source = tmp_path / "numerics.st"
    source.write_text(f"PROGRAM Main\nVAR\n{decls}\nEND_VAR\n{body}\nEND_PROGRAM\n",
                      encoding="utf-8")
    try:
        program = load([str(source)])
    except LoadError as exc:
        pytest.fail("rejected: " + "; ".join(f"{d.code}: {d.message}" for d in exc.diagnostics
                                             if d.code.startswith("E")))
    program.run(cycles)
    return program.instance("Main")


def f32(x: float) -> float:
    """The REAL nearest `x` (beyond the range ±inf)."""
    with np.errstate(over="ignore"):
        return float(np.float32(x))


def single_bits(x: float) -> int:
    return struct.unpack("<I", struct.pack("<f", x))[0]


def is_single(x: Any) -> bool:
    """`x` is a float that a REAL can hold."""
    return isinstance(x, float) and (math.isnan(x) or math.isinf(x) or f32(x) == x)


def half_away(x: float) -> int:
    """REAL_TO_INT's CODESYS rounding: to nearest, halves away from zero."""
    return int(math.copysign(math.floor(abs(x) + 0.5), x))


# ------------------------------------------------------------------ defect 1


def test_real_to_int_converts_the_real_product(tmp_path):
    """`REAL_TO_INT(a * b)` converts the REAL product 25.5 (exactly), so 26; the double
    product 25.4999993... gave 25."""
    a, b = np.float32(86.0), np.float32(0.29651162028312683)
    product = float(a * b)                        # one single-precision multiplication
    assert product == 25.5 and half_away(product) == 26
    assert float(a) * float(b) < 25.5             # the double product, which rounds to 25
    main = run(tmp_path, "a : REAL := 86.0; b : REAL := 0.29651162028312683; "
                         "i : INT; j : INT; p : REAL;",
               "i := REAL_TO_INT(a * b);\np := a * b;\nj := REAL_TO_INT(p);")
    assert (main.read("p"), main.read("j")) == (25.5, 26)
    assert main.read("i") == 26


def test_real_to_lreal_of_sqrt_widens_the_single_root(tmp_path):
    """`REAL_TO_LREAL(SQRT(r))` is the single-precision root widened, not the double root."""
    root = float(np.sqrt(np.float32(2.0)))
    assert root == 1.4142135381698608 and root != math.sqrt(2.0)
    main = run(tmp_path, "r : REAL := 2.0; l : LREAL;", "l := REAL_TO_LREAL(SQRT(r));")
    assert main.read("l") == root


# ------------------------------------------------------------------ defect 2

def test_max_sees_the_wrapped_int(tmp_path):
    """An INT input holds -32768 for `k + 1` of the INT 32767, so MAX(k + 1, 5) is 5 (it
    gave -32768: the register value 32768 was compared, then wrapped on the store)."""
    main = run(tmp_path, "k : INT := 32767; m : INT;", "m := MAX(k + 1, 5);")
    assert main.read("m") == 5


def test_abs_of_the_wrapped_int_is_negative(tmp_path):
    """ABS(-32768) of an INT is the INT -32768 (its INT result wraps), so `ABS(k + 1) < 0`
    is TRUE, as on the PLC."""
    main = run(tmp_path, "k : INT := 32767; b : BOOL; a : INT;",
               "b := ABS(k + 1) < 0;\na := ABS(k + 1);")
    assert main.read("a") == -32768
    assert main.read("b") is True


NARROW = {"SINT": (127, -128), "USINT": (255, 0), "UINT": (65535, 0),
          "BYTE": (255, 0), "WORD": (65535, 0), "INT": (32767, -32768)}

# Each call gives `expected` when its input holds the wrapped value `low` of `k + 1`
# (k the type's largest value), and something else when it sees the register value.
CALLS = {
    "MAX": ("MAX(k + 1, 5)", lambda low: 5),
    "MIN": ("MIN(k + 1, 5)", lambda low: low),
    "LIMIT": ("LIMIT(0, k + 1, 5)", lambda low: 0),
    "SEL": ("SEL(g, 5, k + 1)", lambda low: low),
    "MUX": ("MUX(n, 5, 6, k + 1)", lambda low: low),
    "ABS": ("ABS(k + 1)", lambda low: low),      # ABS(-128) is -128 in a SINT, ABS(0) is 0
    "MOVE": ("MOVE(k + 1)", lambda low: low),
}


# ABS takes ANY_NUM, which the bit strings BYTE and WORD are not (IEC 61131-3; CODESYS V3:
# "any numeric basic data type"): ABS of a BYTE or WORD is refused (E032), not computed.
CASES = [(t, f) for t in sorted(NARROW) for f in sorted(CALLS)
         if not (f == "ABS" and t in ("BYTE", "WORD"))]


@pytest.mark.parametrize("type_name, function", CASES)
def test_a_function_input_is_a_store_into_its_type(tmp_path, type_name, function):
    """`ok := f(... k + 1 ...) = expected`: the comparison is computed in a register, so it
    is TRUE only if the function saw (and gave) a value of the type."""
    high, low = NARROW[type_name]
    call, expect = CALLS[function]
    expected = expect(low)
    main = run(tmp_path, f"k : {type_name} := {high}; g : BOOL := TRUE; n : INT := 2; "
                         f"m : {type_name}; ok : BOOL;",
               f"ok := {call} = {expected};\nm := {call};")
    assert main.read("m") == expected
    assert main.read("ok") is True, f"{call} = {expected} is FALSE with k : {type_name}"


def test_an_integer_given_to_a_real_input_becomes_a_real(tmp_path):
    """(Found by tests/test_differential.py.) MAX(i, x) of an INT i and a REAL x has REAL
    inputs: the INT 0 is the REAL 0.0, whose negation is -0.0, and MAX(u, l) of the UDINT
    4294967295 and an LREAL is the LREAL 4294967295.0, whose product with u is a double."""
    main = run(tmp_path, "i : INT := 0; x : REAL := -1.0; r : REAL; u : UDINT := 4294967295; "
                         "l : LREAL; q : LREAL; z : LREAL := -1.0; w : LREAL;",
               "r := -MAX(i, x);\nq := MAX(u, l) * u;\nw := MAX(z, 0);")
    got = {n: main.read(n) for n in ("r", "q", "w")}
    expected = {"r": -0.0, "q": 4294967295.0 * 4294967295.0, "w": 0.0}    # q 1.8446744065119617e19
    wrong = {n: got[n] for n in got if not (isinstance(got[n], float) and got[n] == expected[n]
                                            and str(got[n]) == str(expected[n]))}
    assert not wrong, f"got {wrong}, expected {({n: expected[n] for n in wrong})}"


# ------------------------------------------------------------------ defect 3


@pytest.mark.parametrize("decl, body, name, expected", [
    ("r : REAL;", "r := x * 1.0E39;", "r", math.inf),
    ("r : REAL;", "r := x + 3.5E38;", "r", math.inf),
    ("b : BOOL;", "b := x < 1.0E39;", "b", True),
    ("r : REAL;", "r := -x * 1.0E39;", "r", -math.inf),
])
def test_a_real_literal_beyond_the_range_is_infinity(tmp_path, decl, body, name, expected):
    """A REAL literal beyond FLT_MAX in an expression is +inf as the FPU computes it (it
    crashed the generated code: NameError: name 'inf' is not defined)."""
    assert f32(1.0e39) == math.inf and f32(3.5e38) == math.inf    # as a REAL
    main = run(tmp_path, f"x : REAL := 1.0; {decl}", body)
    assert main.read(name) == expected


def test_the_largest_real_literal_is_flt_max(tmp_path):
    """`3.4028235E38`, FLT_MAX's usual spelling, is above FLT_MAX as a decimal but rounds to
    it: a REAL literal is the single nearest its text, typed or not."""
    assert f32(3.4028235e38) == FLT_MAX
    main = run(tmp_path, "x : REAL := 1.0; r : REAL; t : REAL;",
               "r := x * 3.4028235E38;\nt := REAL#3.4028235E38;")
    assert main.read("r") == FLT_MAX
    assert main.read("t") == FLT_MAX


# ------------------------------------------------------------------ defect 4


def test_an_overflowing_constant_real_fold_is_infinity(tmp_path):
    """`REAL#3.0E38 * REAL#10.0` folds with run-time rounding: +inf, never the double
    3.0000000054977558e+39, which no REAL holds."""
    with np.errstate(over="ignore"):
        assert float(np.float32(3.0e38) * np.float32(10.0)) == math.inf
    main = run(tmp_path, "h : REAL; x : REAL := 3.0E38; g : REAL;",
               "h := REAL#3.0E38 * REAL#10.0;\ng := x * REAL#10.0;")
    h = main.read("h")
    assert h != 3.0000000054977558e+39 and is_single(h)
    assert h == math.inf and main.read("g") == math.inf


# ------------------------------------------------------------------ every operation


def test_a_loop_rounds_at_every_operation(tmp_path):
    """`x := x * 1.0001 + 0.3;` from 1.0, 5,000 times: 1947.8544 with single-precision
    rounding at every operation (1947.7764 with double intermediates)."""
    x, c, d = np.float32(1.0), np.float32(1.0001), np.float32(0.3)
    for _ in range(5000):
        x = x * c + d                               # two float32 operations
    expected = float(x)
    assert f"{expected:.4f}" == "1947.8544"
    y = 1.0
    for _ in range(5000):
        y = f32(y * float(c) + float(d))            # double intermediates, rounded on store
    assert f"{y:.4f}" == "1947.7764"
    main = run(tmp_path, "x : REAL := 1.0; i : INT;",
               "FOR i := 1 TO 5000 DO\n    x := x * 1.0001 + 0.3;\nEND_FOR;")
    got = main.read("x")
    assert is_single(got) and single_bits(got) == single_bits(expected), got
