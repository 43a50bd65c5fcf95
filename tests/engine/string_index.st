// Tests indexing a STRING as CODESYS and TwinCAT do: s[i] is the code (a BYTE; a WORD
// for a WSTRING) of the character at position i from 0, 0 at the end; writing one
// changes that character, 0 ends the string there, one written at the end appends.
// run: --cycles 1
// expect: Main.s = "HellO!"
// expect: Main.c = 101
// expect: Main.t = 0
// expect: Main.m = {"text": "xY"}
// expect: Main.wc = 98
// expect: Main.cut = "abc"
TYPE ST_Msg : STRUCT text : STRING(8); END_STRUCT END_TYPE
FUNCTION Upper1 : BOOL
VAR_IN_OUT
    s : STRING;
END_VAR
    IF s[0] >= 97 AND s[0] <= 122 THEN
        s[0] := s[0] - 32;
    END_IF
    Upper1 := TRUE;
END_FUNCTION
PROGRAM Main
VAR
    s : STRING(10) := 'hello';
    c : BYTE;
    t : BYTE;
    m : ST_Msg;
    w : WSTRING := "ab";
    wc : WORD;
    ok : BOOL;
    cut : STRING := 'abcdef';
END_VAR
    c := s[1];
    t := s[5];
    s[4] := 79;
    s[5] := 33;
    m.text := 'xy';
    m.text[1] := 89;
    wc := w[1];
    ok := Upper1(s);
    cut[3] := 0;
END_PROGRAM
