// Tests a FUNCTION writing through its REFERENCE TO inputs (TwinCAT code does: the input
// is the reference, what it refers to is the caller's variable and may be written).
// run: --cycles 2
// expect: Main.e = {"stamp": 42, "count": 2}
// expect: Main.k = 21
// expect: Main.ok = true
TYPE ST_Event : STRUCT stamp : DINT; count : INT; END_STRUCT END_TYPE
FUNCTION Touch : BOOL
VAR_INPUT
    ev : REFERENCE TO ST_Event;
    plain : ST_Event;
    n : REFERENCE TO INT;
END_VAR
    ev.stamp := 42;
    ev.count := ev.count + 1;
    n := n + 10;
    Touch := TRUE;
END_FUNCTION
PROGRAM Main
VAR
    e : ST_Event;
    k : INT := 1;
    ok : BOOL;
END_VAR
    ok := Touch(ev := e, plain := e, n := k);
END_PROGRAM
