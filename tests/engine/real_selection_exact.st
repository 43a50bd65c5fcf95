// Tests that MIN, MAX, LIMIT, SEL and ABS of REAL values store exactly what a REAL holds:
// the compiler skips the rounding of a selection among single-precision values, so a
// product computed in double and passed to a REAL input must already be rounded there.
// expect: Main.lim = 0.10000000149011612
// expect: Main.lo = 0.30000001192092896
// expect: Main.hi = 0.30000001192092896
// expect: Main.pick = 0.30000001192092896
// expect: Main.mag = 0.30000001192092896
// expect: Main.via_input = 0.09000000357627869
// expect: Main.via_temp = 0.09000000357627869
FUNCTION KeepPositive : REAL
VAR_INPUT
    x : REAL;
END_VAR
    KeepPositive := MAX(x, 0.0);
END_FUNCTION

PROGRAM Main
VAR
    a : REAL := 0.3;
    lim, lo, hi, pick, mag, via_input, via_temp : REAL;
END_VAR
VAR_TEMP
    t : REAL;
END_VAR
    lim := LIMIT(0.0, a, 0.1);
    lo := MIN(a, 1.0E6);
    hi := MAX(-a, a);
    pick := SEL(a > 0.0, 0.0, a);
    mag := ABS(-a);
    via_input := KeepPositive(a * a);
    t := a * a;
    via_temp := MAX(t, 0.0);
END_PROGRAM
