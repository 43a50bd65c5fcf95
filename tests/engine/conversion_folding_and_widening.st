// Tests conversions: of constants and REAL arithmetic of literals, which the compiler
// computes at compile time with the run time's own converters (the results must be
// those of the same code run at run time: the variables' twins `v_...`). A REAL
// intermediate is a double (0.1 + 0.2 is 0.30000000000000004 in an LREAL), rounded
// once at the REAL store.
// Integer to REAL: values beyond 2**24 round to nearest even, once.
// expect: Main.period = 0.05000000074505806
// expect: Main.period_l = 0.05
// expect: Main.sum_l = 0.30000000000000004
// expect: Main.sum_r = 0.30000001192092896
// expect: Main.neg = -10.0
// expect: Main.int_min = -32768.0
// expect: Main.rounded = 16777216.0
// expect: Main.v_rounded = 16777216.0
// expect: Main.v_udint = 4294967296.0
// expect: Main.v_uint = 65535.0
// expect: Main.v_sint_l = -128.0
// expect: Main.half_up = 3
// expect: Main.half_down = -3
// expect: Main.narrowed = 44
// expect: Main.v_narrowed = 44
// expect: Main.ms = 1000
// expect: Main.back = -5
// An integer argument is widened to the conversion's input type as a store into it: the
// difference of two INTs is a DINT's 65535 for DINT_TO_REAL, an INT's -1 for INT_TO_REAL.
// Integer literals beyond 2**53 fold exactly (not through a double).
// expect: Main.u_max = 4294967295
// expect: Main.v_u_max = 4294967295
// expect: Main.beyond_53 = 9007199254740992.0
// expect: Main.widened = 65535.0
// expect: Main.narrow_input = -1.0
// expect: Main.sum_rounded = 16777220.0
PROGRAM Main
VAR CONSTANT
    CYCLE : TIME := T#50ms;
END_VAR
VAR
    period : REAL;
    period_l : LREAL;
    sum_l : LREAL;
    sum_r : REAL;
    neg : REAL;
    int_min : REAL;
    rounded : REAL;
    v_rounded : REAL;
    v_udint : REAL;
    v_uint : REAL;
    v_sint_l : LREAL;
    half_up : INT;
    half_down : INT;
    narrowed : SINT;
    v_narrowed : SINT;
    ms : DINT;
    back : INT;
    big : DINT := 16777217;
    most : UDINT := 4294967295;
    word_max : UINT := 65535;
    sint_min : SINT := -128;
    three_hundred : INT := 300;
    a : INT := 32767;
    b : INT := -32768;
    widened : REAL;
    narrow_input : REAL;
    sum_rounded : REAL;
    u_max : UDINT;
    v_u_max : UDINT;
    beyond_53 : REAL;
    ulint_max : ULINT := 18446744073709551615;
END_VAR
    period := TIME_TO_REAL(CYCLE) / 1000.0;
    period_l := TIME_TO_LREAL(CYCLE) / 1000.0;
    sum_l := 0.1 + 0.2;
    sum_r := 0.1 + 0.2;
    neg := INT_TO_REAL(-5) * 2.0;
    int_min := INT_TO_REAL(-32768);
    rounded := DINT_TO_REAL(16777217);
    v_rounded := DINT_TO_REAL(big);
    v_udint := UDINT_TO_REAL(most);
    v_uint := UINT_TO_REAL(word_max);
    v_sint_l := SINT_TO_LREAL(sint_min);
    half_up := REAL_TO_INT(2.5);
    half_down := REAL_TO_INT(-2.5);
    narrowed := INT_TO_SINT(300);
    v_narrowed := INT_TO_SINT(three_hundred);
    ms := TIME_TO_DINT(T#1s);
    back := -REAL_TO_INT(5.0);
    u_max := ULINT_TO_UDINT(18446744073709551615);
    v_u_max := ULINT_TO_UDINT(ulint_max);
    beyond_53 := LINT_TO_REAL(9007199254740993);
    widened := DINT_TO_REAL(a - b);
    narrow_input := INT_TO_REAL(a - b);
    sum_rounded := DINT_TO_REAL(big + 2);
END_PROGRAM
