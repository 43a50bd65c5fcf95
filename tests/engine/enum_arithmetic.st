// Tests arithmetic and bit operations on enumeration values, as CODESYS and TwinCAT
// compute them on the base type unless the type has {attribute 'strict'} (stplc warns,
// W003): a step counter kept in an enumeration, flags combined with OR and tested with
// AND, and an integer stored back into an enumeration variable.
// run: --cycles 4
// expect: Main.step = "Done"
// expect: Main.trail = [1, 2, 3, 3]
// expect: Main.mask = 5
// expect: Main.cleared = 4294967290
// expect: Main.hasRunning = true
// expect: Main.hasStopped = false
// expect: Main.distance = 8
// expect: Main.offset = 9
TYPE E_Step : (Idle, Filling, Heating, Done); END_TYPE

{attribute 'flags'}
TYPE E_State : (Unknown := 16#01, Stopped := 16#02, Running := 16#04) DWORD; END_TYPE

TYPE E_Code : (First := 10, Last := 18) SINT; END_TYPE

PROGRAM Main
VAR
    step : E_Step := Idle;
    trail : ARRAY[0..3] OF INT;
    k : INT;
    mask : DWORD;
    cleared : DWORD;
    hasRunning : BOOL;
    hasStopped : BOOL;
    distance : INT;
    offset : DINT;
END_VAR
    IF step < Done THEN
        step := step + 1;
    END_IF
    trail[k] := step;
    k := k + 1;
    mask := E_State.Running OR E_State.Unknown;
    cleared := NOT mask;
    hasRunning := (mask AND E_State.Running) <> 0;
    hasStopped := (mask AND E_State.Stopped) <> 0;
    distance := E_Code.Last - E_Code.First;
    offset := E_Code.First - 1;
END_PROGRAM
