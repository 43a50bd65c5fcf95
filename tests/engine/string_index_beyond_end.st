// Tests the fault for a character written after a string's end: stplc keeps a string's
// characters, not the bytes of its buffer beyond the end, and says so.
// run: --cycles 1
// expect-fault: 10 character 65 written at 4, after the end (2) of the string 's'
PROGRAM Main
VAR
    s : STRING(10) := 'ab';
    k : INT := 4;
END_VAR
    s[k] := 65;
END_PROGRAM
