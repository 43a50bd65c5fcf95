// Tests REAL stores and divisions with constant operands, which the compiler rounds and
// divides at compile time or without the division-by-zero guard: a literal stored in a
// REAL is rounded to single precision (0.1 is 0.100000001490116...), an LREAL keeps it;
// a division by a literal zero still gives signed infinity and 0.0 / 0.0 NaN, without
// a fault.
// expect: Main.r = 0.10000000149011612
// expect: Main.l = 0.1
// expect: Main.big = 3.4028234663852886e+38
// expect: Main.quarter = 0.25
// expect: Main.third = 0.3333333432674408
// expect: Main.pos = Infinity
// expect: Main.neg = -Infinity
// expect: Main.nan_is_nan = true
// expect: Main.from_int = 16777216.0
PROGRAM Main
VAR
    r : REAL;
    l : LREAL;
    big : REAL;
    one : REAL := 1.0;
    quarter : REAL;
    third : REAL;
    pos : REAL;
    neg : REAL;
    nan_value : REAL;
    nan_is_nan : BOOL;
    from_int : REAL;
END_VAR
    r := 0.1;
    l := 0.1;
    big := 3.4028234663852886E38;
    quarter := one / 4.0;
    third := one / 3.0;
    pos := one / 0.0;
    neg := -one / 0.0;
    nan_value := 0.0 / 0.0;
    nan_is_nan := nan_value <> nan_value;
    from_int := 16777217;
END_PROGRAM
