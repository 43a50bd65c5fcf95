// Tests direct addresses in statements (`%QW2 := 5`, `a := %IX0.0`): each is the unnamed
// variable at that address, of its size's bit-string type, loaded and stored with the
// image by every task like a located variable. A located variable at the same address
// sees the direct write at its next scan; another task reads it at its own scan start.
// run: --duration 50ms
// expect: M.w = 5
// expect: M.seen = 9
// expect: M.out = 8
// expect: M.bit = false
// expect: M.low = 1
// expect: O.copy = 9
// expect: O.counter = 6
// expect: O.flag = true
PROGRAM Main
VAR
    w : INT;
    out AT %QW2 : INT;      (* the same word as %QW2, declared *)
    seen : WORD;
    bit : BOOL;
    low : BYTE;
END_VAR
    %QW2 := INT_TO_WORD(w + 5);
    seen := %QW2;           (* this scan's write, read back *)
    w := w + 1;
    bit := %QX2.0;          (* bit 0 of the word as the scan started (8: even) *)
    low := %QB3;            (* the high byte of %QW2 (little-endian): 0 ... *)
    low := low + 1;         (* ... plus one *)
    %QX4.1 := TRUE;
END_PROGRAM

PROGRAM Other
VAR
    copy : WORD;
    counter : DWORD;
    flag : BOOL;
END_VAR
    copy := %QW2;           (* Main's output, as this task's scan sees it *)
    %MD8 := %MD8 + 2;
    counter := %MD8;
    flag := %QX4.1;
END_PROGRAM

CONFIGURATION C
    RESOURCE R ON PLC
        TASK Fast (INTERVAL := T#10ms, PRIORITY := 1);
        TASK Slow (INTERVAL := T#20ms, PRIORITY := 2);
        PROGRAM M WITH Fast : Main;
        PROGRAM O WITH Slow : Other;
    END_RESOURCE
END_CONFIGURATION
