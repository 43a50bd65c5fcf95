// Tests SIZEOF of a type (a STRUCT, an elementary type), as of a variable, and a local
// CONSTANT sizing an array declared before the constant's VAR CONSTANT block.
// run: --cycles 1
// expect: Main.eventSize = 16
// expect: Main.realSize = 8
// expect: Main.varSize = 16
// expect: Main.buffer.last = 19
TYPE ST_Event : STRUCT stamp : DINT; code : INT; text : STRING(9); END_STRUCT END_TYPE

FUNCTION_BLOCK FB_Buffer
VAR
    bytes : ARRAY[0..MAX_BYTES] OF BYTE;
END_VAR
VAR_OUTPUT
    last : DINT;
END_VAR
VAR CONSTANT
    MAX_BYTES : INT := SLOTS * 2 - 1;
    SLOTS : INT := 10;
END_VAR
    last := UPPER_BOUND(bytes, 1);
END_FUNCTION_BLOCK

PROGRAM Main
VAR
    eventSize : UDINT;
    realSize : UDINT;
    varSize : UDINT;
    e : ST_Event;
    buffer : FB_Buffer;
END_VAR
    eventSize := SIZEOF(ST_Event);
    realSize := SIZEOF(LREAL);
    varSize := SIZEOF(e);
    buffer();
END_PROGRAM
