// Tests a FOR loop whose body sets a bit of its own counter: the loop steps from the
// changed counter, as the PLC's loop does (0, 2, 4, ... with bit 0 set each round), so
// it cannot run as a Python range loop.
// expect: Main.n = 6
// expect: Main.i = 12
PROGRAM Main
VAR
    i : INT;
    n : INT;
END_VAR
    n := 0;
    FOR i := 0 TO 10 DO
        i.0 := TRUE;
        n := n + 1;
    END_FOR
END_PROGRAM
