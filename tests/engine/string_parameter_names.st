// Tests the string functions called with the parameter names CODESYS and TwinCAT give
// them (STR, STR1, STR2, SIZE, LEN, POS) as well as IEC's (IN, IN1, IN2, L, P).
// run: --cycles 1
// expect: Main.s = "bXc"
// expect: Main.n = 33
// expect: Main.l = "abc"
PROGRAM Main
VAR
    s : STRING;
    n : INT;
    l : STRING;
END_VAR
    s := CONCAT(STR1 := 'ab', STR2 := 'cd');
    l := LEFT(STR := s, SIZE := 3);
    n := FIND(STR1 := s, STR2 := 'c');
    s := MID(STR := s, LEN := 2, POS := 2);
    s := INSERT(STR1 := s, STR2 := 'X', POS := 1);
    n := n * 10 + LEN(STR := s);
END_PROGRAM
