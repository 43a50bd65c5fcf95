// Tests SIZEOF in constant expressions, as TwinCAT code sizes its buffers: array bounds
// and a global CONSTANT from the size of a type (and of an elementary type); raw[64] is
// the dump's last element, [63].
// run: --cycles 1
// expect: Main.n = 136
// expect: Main.raw[63] = 1
// expect: GLOBALS.BUFFER_BYTES = 64
TYPE ST_Event : STRUCT stamp : DINT; code : INT; text : STRING(9); END_STRUCT END_TYPE
VAR_GLOBAL CONSTANT
    EVENTS : UDINT := 4;
    BUFFER_BYTES : UDINT := SIZEOF(ST_Event) * EVENTS;
END_VAR
PROGRAM Main
VAR
    raw : ARRAY[1..SIZEOF(ST_Event) * EVENTS] OF BYTE;
    words : ARRAY[0..SIZEOF(LREAL) - 1] OF BYTE;
    n : UDINT;
END_VAR
    n := SIZEOF(raw) + SIZEOF(words) + BUFFER_BYTES;
    raw[64] := 1;
END_PROGRAM
