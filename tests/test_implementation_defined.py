"""Where IEC 61131-3 leaves a result to the implementation, stplc does what CODESYS (and
TwinCAT, on the same compiler) documents: one test per choice docs/semantics.md lists
under "Implementation-defined choices". The expected values come from the vendors' pages
cited there, not from stplc's output; a test marked xfail (strict) states a documented
result that stplc does not give yet, so fixing the engine turns it into an XPASS.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from st_runtime.runtime.faults import PlcFault
from st_runtime.runtime.program import load


def run_body(tmp_path: Path, decls: str, body: str, watchdog_s: float = 1.0):
    """One scan of PROGRAM Main with these declarations and this body; its instance."""
    path = tmp_path / "main.st"
    path.write_text(f"PROGRAM Main\nVAR\n{decls}\nEND_VAR\n{body}\nEND_PROGRAM\n",
                    encoding="utf-8")
    program = load([str(path)], watchdog_s=watchdog_s)
    program.scan()
    return program.instance("Main")


# ------------------------------------------------------- REAL to integer: halves

# Beckhoff, Tc2_Math LTRUNC ("example results of various rounding functions"):
# TO_LINT(0.5) = 1, TO_LINT(-0.5) = -1, TO_LINT(1.5) = 2, TO_LINT(-1.5) = -2; CODESYS,
# "Conversion: REAL, LREAL": REAL_TO_INT(-1.5) = -2; TwinCAT REAL/LREAL_TO_<type>:
# REAL_TO_INT(1.5) = 2, REAL_TO_INT(1.4) = 1, REAL_TO_INT(-1.4) = -1. Halves go away from
# zero (IEC 60559's ties-to-even would give 0, 0, 2, -2, 2, -2, 4).
HALVES = [(0.5, 1), (-0.5, -1), (1.5, 2), (-1.5, -2), (2.5, 3), (-2.5, -3), (3.5, 4),
          (-3.5, -4), (1.4, 1), (-1.4, -1), (2.7, 3), (-2.7, -3)]


@pytest.mark.parametrize("function, source", [
    ("REAL_TO_INT", "REAL"), ("TO_INT", "REAL"), ("LREAL_TO_INT", "LREAL"),
    ("TO_INT", "LREAL")])
def test_real_to_int_rounds_halves_away_from_zero(tmp_path, function, source):
    decls = "\n".join(f"x{k} : {source} := {value!r}; y{k} : INT; c{k} : INT;"
                      for k, (value, _) in enumerate(HALVES))
    body = "\n".join(f"y{k} := {function}(x{k}); c{k} := {function}({value!r});"
                     for k, (value, _) in enumerate(HALVES))
    main = run_body(tmp_path, decls, body)
    for k, (value, expected) in enumerate(HALVES):
        assert (main.read(f"y{k}"), main.read(f"c{k}")) == (expected, expected), value


def test_wider_conversions_round_halves_the_same_way(tmp_path):
    # 2**52 - 1.5 is a half an LREAL holds exactly (ties-to-even would give ...494); the
    # LREAL just below 0.5 rounds to 0 (adding 0.5 and truncating would give 1).
    main = run_body(tmp_path, "a : REAL := 2.5; b : LREAL := -2.5; c : LREAL := 4503599627370494.5;"
                    "e : LREAL := 0.49999999999999994; da : DINT; lb : LINT; lc : LINT; "
                    "ua : UDINT; le : LINT;",
                    "da := REAL_TO_DINT(a); lb := LREAL_TO_LINT(b); lc := TO_LINT(c);"
                    "ua := REAL_TO_UDINT(a); le := LREAL_TO_LINT(e);")
    assert [main.read(n) for n in ("da", "lb", "lc", "ua", "le")] == \
        [3, -3, 4503599627370495, 3, 0]


# --------------------------------------- REAL to integer: outside the target's range

# CODESYS, "Conversion: REAL, LREAL": in range, every system converts alike; out of range
# "the first bytes of the number are not taken into account", a REAL being converted to
# UDINT first and then cast to the target. The integer keeps the target's low bytes
# (two's complement): -1 -> UINT 65535, 300 -> SINT 44, 5.0E9 -> UDINT 5e9 mod 2**32.
# TwinCAT calls the result undefined (possibly an exception); stplc never faults.
@pytest.mark.parametrize("call, expected", [
    ("REAL_TO_UINT(neg)", 65535), ("REAL_TO_USINT(neg)", 255), ("REAL_TO_WORD(neg)", 65535),
    ("REAL_TO_UDINT(neg)", 4294967295), ("REAL_TO_SINT(big)", 44), ("REAL_TO_BYTE(big)", 44),
    ("REAL_TO_USINT(big)", 44), ("REAL_TO_UDINT(huge)", 5_000_000_000 - 2**32),
    ("REAL_TO_DINT(huge)", 5_000_000_000 - 2**32), ("REAL_TO_INT(huge)", -3584),
    ("LREAL_TO_UINT(lneg)", 65535), ("LREAL_TO_SINT(lbig)", 44),
])
def test_out_of_range_real_keeps_the_low_bytes_of_the_target(tmp_path, call, expected):
    target = call.split("_TO_")[1].split("(")[0]
    main = run_body(tmp_path, f"neg : REAL := -1.0; big : REAL := 300.0; huge : REAL := 5.0E9;"
                    f"lneg : LREAL := -1.0; lbig : LREAL := 300.0; r : {target};",
                    f"r := {call};")
    assert main.read("r") == expected


# ------------------------------------------------------- the FOR counter after the loop

# CODESYS and TwinCAT, "ST instruction FOR": the counter is compared with the end value
# before each round and increased by the step after each round; so the loop leaves it at
# the first value past the end (the start value when the loop never ran).
@pytest.mark.parametrize("loop, expected, rounds", [
    ("FOR i := 1 TO 10 DO", 11, 10),
    ("FOR i := 1 TO 9 BY 3 DO", 10, 3),
    ("FOR i := 1 TO 10 BY 3 DO", 13, 4),
    ("FOR i := 10 TO 1 BY -3 DO", -2, 4),
    ("FOR i := 10 TO 1 DO", 10, 0),
    ("FOR i := 1 TO 5 BY step DO", 6, 5),            # a variable step: the general loop
    ("FOR i := 1 TO last DO", 6, 5),                 # a variable end
    ("FOR i := 1 TO 5 DO p := ADR(i);", 6, 5),       # the counter's address taken
    ("FOR i := 1 TO 10 DO IF i = 4 THEN EXIT; END_IF", 4, 3),   # EXIT keeps its round's
])
def test_the_for_counter_ends_one_step_past_the_end(tmp_path, loop, expected, rounds):
    main = run_body(tmp_path, "i : INT; n : INT; step : INT := 1; last : INT := 5; "
                    "p : POINTER TO INT;",
                    f"{loop}\n n := n + 1;\nEND_FOR")
    assert (main.read("i"), main.read("n")) == (expected, rounds)


def test_codesys_example_of_the_for_loop(tmp_path):
    # The help's own example: iVar1 starts at 1 and is 32 after the loop.
    main = run_body(tmp_path, "iCounter : INT; iVar1 : INT := 1; Erg : INT;",
                    "FOR iCounter := 1 TO 5 BY 1 DO iVar1 := iVar1 * 2; END_FOR; Erg := iVar1;")
    assert (main.read("Erg"), main.read("iCounter")) == (32, 6)


# ------------------------------------------------ a FOR loop at the counter type's limit

# CODESYS, "ST Statement: FOR": an end value equal to the upper limit of the counter's
# type gives an infinite loop (its example: a SINT counter with end value 127). The
# counter wraps and the loop goes on, until the watchdog ends the scan.
@pytest.mark.parametrize("decls, loop, outside", [
    ("i : INT;", "FOR i := 32760 TO 32767 DO", "i < 32760"),
    ("i : SINT;", "FOR i := 120 TO 127 DO", "i < 120"),
    ("i : UINT;", "FOR i := 65530 TO 65535 DO", "i < 65530"),
    ("i : SINT;", "FOR i := -120 TO -128 BY -1 DO", "i > -120"),   # the lower limit
])
def test_a_for_loop_ending_at_the_type_limit_never_ends(tmp_path, decls, loop, outside):
    path = tmp_path / "main.st"
    path.write_text(f"PROGRAM Main\nVAR\n{decls} n : DINT; wrapped : BOOL;\nEND_VAR\n"
                    f"{loop}\n n := n + 1; wrapped := wrapped OR ({outside});\nEND_FOR\n"
                    "END_PROGRAM\n", encoding="utf-8")
    program = load([str(path)], watchdog_s=0.2)
    with pytest.raises(PlcFault, match="watchdog"):
        program.scan()
    main = program.instance("Main")
    assert main.read("n") > 1000                     # far more than the 6 to 9 rounds
    assert main.read("wrapped") is True              # the counter wrapped past its limit


# ------------------------------------------------------------- counters at their limits

def pulses(counter: str, count: int) -> str:
    """`count` rising edges of a counter's count input, in one scan."""
    return (f"FOR k := 1 TO {count} DO {counter}(CU := TRUE); {counter}(CU := FALSE); END_FOR; ")


def test_ctu_counts_past_pv_and_stops_at_the_top_of_cv(tmp_path):
    # IEC 61131-3 (CTU: `ELSIF CU AND (CV < PVmax) THEN CV := CV + 1`) and CODESYS's
    # Standard library ("Q: TRUE if CV >= PV"): counting goes on past PV, and CV does not
    # overflow (Beckhoff, Standard.lib CTU: "i.e. if no overflow is caused"). stplc's CTU
    # is IEC's, CV an INT: it stops at 32767.
    main = run_body(tmp_path, "c : CTU; k : DINT; early : INT; q : BOOL;",
                    f"c(R := TRUE, PV := 3); c(R := FALSE); {pulses('c', 5)}"
                    f"early := c.CV; q := c.Q; {pulses('c', 40_000)}")
    assert (main.read("early"), main.read("q")) == (5, True)
    assert main.read("c.CV") == 32767 and main.read("c.Q") is True


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="stplc's CTD is IEC's with an "
                   "INT CV, counting down to -32768; CODESYS's (CV a WORD) stops at 0")
def test_ctd_does_not_count_below_zero(tmp_path):
    # Beckhoff, Standard.lib / Tc2_Standard CTD (the CODESYS library): "CV will be lowered
    # by 1 provided CV is greater than 0 (i.e., it doesn't cause the value to fall below 0)".
    main = run_body(tmp_path, "d : CTD; k : DINT;",
                    "d(LD := TRUE, PV := 2); d(LD := FALSE);"
                    "FOR k := 1 TO 5 DO d(CD := TRUE); d(CD := FALSE); END_FOR")
    assert (main.read("d.CV"), main.read("d.Q")) == (0, True)


def test_counters_take_codesys_input_names(tmp_path):
    # CODESYS Standard library, CTU / CTD / CTUD: inputs RESET and LOAD (IEC's R and LD).
    main = run_body(tmp_path, "c : CTU; d : CTD; u : CTUD; k : DINT; seen : BOOL;",
                    "c(RESET := TRUE, PV := 2); c(RESET := FALSE);"
                    "d(LOAD := TRUE, PV := 2); d(LOAD := FALSE);"
                    "u(LOAD := TRUE, PV := 4); u(LOAD := FALSE, RESET := TRUE); u(RESET := FALSE);"
                    f"{pulses('c', 3)} seen := c.RESET;")
    assert (main.read("c.CV"), main.read("d.CV"), main.read("u.CV")) == (3, 2, 0)
    assert main.read("seen") is False


# ------------------------------------------------------------------------ shifts

# CODESYS, "Operator: SHR" / "SHL": the operand's data type sets the number of bits; its
# examples: SHR(BYTE#16#45, 2) = 16#11, SHR(WORD#16#0045, 2) = 16#0011,
# SHL(BYTE#16#45, 2) = 16#14, SHL(WORD#16#0045, 2) = 16#0114. Bit strings fill with zeros.
@pytest.mark.parametrize("decls, call, expected", [
    ("x : BYTE := 16#45; r : BYTE;", "SHR(x, 2)", 0x11),
    ("x : WORD := 16#0045; r : WORD;", "SHR(x, 2)", 0x0011),
    ("x : BYTE := 16#45; r : BYTE;", "SHL(x, 2)", 0x14),
    ("x : WORD := 16#0045; r : WORD;", "SHL(x, 2)", 0x0114),
    ("x : BYTE := 16#F0; r : BYTE;", "SHR(x, 2)", 0x3C),
    ("x : WORD := 16#8000; r : WORD;", "SHR(x, 15)", 1),
    ("x : DWORD := 16#80000000; r : DWORD;", "SHR(x, 31)", 1),
])
def test_shifts_of_bit_strings_fill_with_zeros_in_the_operand_width(tmp_path, decls, call,
                                                                     expected):
    assert run_body(tmp_path, decls, f"r := {call};").read("r") == expected


@pytest.mark.parametrize("type_name", ["SINT", "INT", "DINT", "LINT"])
def test_shr_of_a_signed_value_is_arithmetic(tmp_path, type_name):
    # CODESYS V2.3 help, "SHR": for signed data types such as INT an arithmetic shift is
    # done, filling with the topmost bit (CODESYS V3's page says nothing of signed
    # operands; CODESYS Static Analysis SA0052 flags such shifts as unusual).
    main = run_body(tmp_path, f"x : {type_name} := -16; r : {type_name}; s : {type_name};",
                    "r := SHR(x, 2); s := SHR(x, 1);")
    assert (main.read("r"), main.read("s")) == (-4, -8)
