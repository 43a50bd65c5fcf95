// Tests MIN, MAX and LIMIT, which the compiler writes out as comparisons: the operands
// are evaluated once each, left to right (Tick counts its calls), and a NaN operand
// gives what it gives in the comparison `MAX(a, b) = b only if b > a`, `MIN(a, b) = b
// only if b < a` (LIMIT is MIN(MAX(mn, in), mx)): MAX(NaN, 1) is NaN, MAX(1, NaN) is 1.
// expect: Main.left_first = 10
// expect: Main.limited = 40
// expect: Main.lowest = 6
// expect: GLOBALS.gCalls = 7
// expect: Main.max_nan_first = true
// expect: Main.max_nan_second = 1.0
// expect: Main.min_nan_first = true
// expect: Main.min_nan_second = 1.0
// expect: Main.limit_nan_in = 0.0
// expect: Main.limit_nan_low = true
// expect: Main.mixed = 2.5
// expect: Main.ints = -3
VAR_GLOBAL
    gCalls : DINT;
END_VAR

FUNCTION Tick : DINT
    gCalls := gCalls + 1;
    Tick := gCalls;
END_FUNCTION

PROGRAM Main
VAR
    left_first : DINT;
    limited : DINT;
    lowest : DINT;
    nan : REAL;
    r : REAL;
    max_nan_first : BOOL;
    max_nan_second : REAL;
    min_nan_first : BOOL;
    min_nan_second : REAL;
    limit_nan_in : REAL;
    limit_nan_low : BOOL;
    mixed : REAL;
    ints : DINT;
    a : DINT := -3;
    b : DINT := 7;
END_VAR
    left_first := MAX(Tick() * 10, Tick());          (* 10 and 2 *)
    limited := LIMIT(Tick(), Tick() * 10, Tick() * 100);   (* 3, 40, 500 *)
    lowest := MIN(Tick(), Tick());                   (* 6 and 7 *)
    nan := 0.0 / 0.0;
    r := MAX(nan, 1.0);
    max_nan_first := r <> r;
    max_nan_second := MAX(1.0, nan);
    r := MIN(nan, 1.0);
    min_nan_first := r <> r;
    min_nan_second := MIN(1.0, nan);
    limit_nan_in := LIMIT(0.0, nan, 10.0);
    r := LIMIT(nan, 5.0, 10.0);
    limit_nan_low := r <> r;
    mixed := MAX(2, 2.5);
    ints := MIN(a, b);
END_PROGRAM
