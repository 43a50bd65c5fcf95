// Tests methods and properties written after their FUNCTION_BLOCK's END_FUNCTION_BLOCK,
// as text exports of CODESYS V3 and TwinCAT write them: they belong to the block before
// them, reached through an instance and through an interface.
// run: --cycles 3
// expect: Main.ok = true
// expect: Main.count = 3
// expect: Main.viaInterface = 6
INTERFACE I_Counter
METHOD Bump : INT
END_METHOD
END_INTERFACE

FUNCTION_BLOCK FB_Counter IMPLEMENTS I_Counter
VAR
    n : INT;
END_VAR
END_FUNCTION_BLOCK

METHOD Bump : INT
    n := n + 1;
    Bump := n;
END_METHOD

PROPERTY Count : INT
GET
    Count := n;
END_GET
END_PROPERTY

PROGRAM Main
VAR
    counter : FB_Counter;
    other : FB_Counter;
    itf : I_Counter;
    ok : BOOL;
    count : INT;
    viaInterface : INT;
END_VAR
    ok := counter.Bump() > 0;
    count := counter.Count;
    itf := other;
    itf.Bump();
    viaInterface := itf.Bump();
END_PROGRAM
