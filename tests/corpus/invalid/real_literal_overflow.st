// Tests W009: untyped real literals beyond the range of REAL where the context makes them
// REALs (they are infinity there), and the same values where they stay LREALs
PROGRAM PRG_RealOverflow
VAR
    x     : REAL := 2.0;
    r     : REAL;
    big   : REAL := 1.0E39;                   // expect: W009
    near  : REAL := 3.4028235E38;             // the largest REAL, as C prints it
    wide  : LREAL;
    seen  : BOOL;
END_VAR
    r := x * 1.0E39;                          // expect: W009
    r := -1.0E39;                             // expect: W009
    seen := x < 3.5E38;                       // expect: W009
    wide := 1.0E39;
    wide := wide * 1.0E300;
    r := r + near + big;
    seen := seen OR wide > 0.0;
END_PROGRAM
