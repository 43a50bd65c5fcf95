// Tests what ABSTRACT, FINAL and IMPLEMENTS ask of function blocks (E016) and the access
// specifiers PRIVATE and PROTECTED of methods and properties (E014)
INTERFACE I_Axis
METHOD Home : BOOL
END_METHOD
PROPERTY Position : REAL
GET
END_GET
END_PROPERTY
END_INTERFACE

FUNCTION_BLOCK FB_HalfAxis IMPLEMENTS I_Axis         // expect: E016 E016
END_FUNCTION_BLOCK

FUNCTION_BLOCK ABSTRACT FB_Drive
METHOD ABSTRACT Enable : BOOL
END_METHOD
METHOD FINAL Reset : BOOL
    Reset := TRUE;
END_METHOD
METHOD PRIVATE Secret : INT
    Secret := 1;
END_METHOD
METHOD PROTECTED Tune : INT
    Tune := Secret();
END_METHOD
END_FUNCTION_BLOCK

FUNCTION_BLOCK FB_Pump EXTENDS FB_Drive              // expect: E016
METHOD Reset : BOOL                                  // expect: E016
    Reset := FALSE;
END_METHOD
METHOD Start : INT
    Start := THIS^.Tune();
END_METHOD
END_FUNCTION_BLOCK

FUNCTION_BLOCK FINAL FB_Valve
METHOD ABSTRACT Open : BOOL                          // expect: E016
END_METHOD
END_FUNCTION_BLOCK

FUNCTION_BLOCK FB_BigValve EXTENDS FB_Valve          // expect: E016
END_FUNCTION_BLOCK

PROGRAM Main
VAR
    drive : FB_Drive;                                // expect: E016
    pump : FB_Pump;
    n : INT;
END_VAR
    n := pump.Tune();                                // expect: E014
    n := pump.Secret();                              // expect: E014
    n := pump.Start();
    n := BOOL_TO_INT(drive.Reset());
END_PROGRAM
