// Tests ABSTRACT function blocks used as CODESYS allows them: instances of the blocks that
// extend them, reached through a REFERENCE TO the abstract base (the override runs), and
// PROTECTED and PRIVATE methods called from where they are visible.
// run: --cycles 2
// expect: Main.pumpRate = 30
// expect: Main.fanRate = 8
// expect: Main.total = 57
FUNCTION_BLOCK ABSTRACT FB_Drive
VAR
    starts : INT;
END_VAR
METHOD ABSTRACT Rate : INT
END_METHOD
METHOD PROTECTED Count : INT
    starts := starts + Unit();
    Count := starts;
END_METHOD
METHOD PRIVATE Unit : INT
    Unit := 1;
END_METHOD
END_FUNCTION_BLOCK

FUNCTION_BLOCK FB_Pump EXTENDS FB_Drive
METHOD Rate : INT
    Rate := 15 * Count();
END_METHOD
END_FUNCTION_BLOCK

FUNCTION_BLOCK FB_Fan EXTENDS FB_Drive
METHOD Rate : INT
    Rate := 4 * Count();
END_METHOD
END_FUNCTION_BLOCK

FUNCTION Sum : INT
VAR_IN_OUT
    drive : FB_Drive;
END_VAR
    Sum := drive.Rate();
END_FUNCTION

PROGRAM Main
VAR
    pump : FB_Pump;
    fan : FB_Fan;
    pumpRate : INT;
    fanRate : INT;
    total : INT;
END_VAR
    pumpRate := Sum(pump);
    fanRate := Sum(fan);
    total := total + pumpRate + fanRate;
END_PROGRAM
