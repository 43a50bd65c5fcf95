(* What a restart keeps: a plain, a RETAIN and a PERSISTENT variable in the program, in
   an FB instance and in the globals, and two ways of telling the first cycle. *)
FUNCTION_BLOCK FB_Counter
VAR
    lost : DINT;              (* a restart initialises it *)
END_VAR
VAR RETAIN
    kept : DINT;              (* a warm restart keeps it *)
END_VAR
VAR PERSISTENT
    lifetime : DINT;          (* warm and cold restarts keep it *)
END_VAR
lost := lost + 1;
kept := kept + 1;
lifetime := lifetime + 1;
END_FUNCTION_BLOCK

VAR_GLOBAL
    gPlain : DINT := 5;
END_VAR
VAR_GLOBAL RETAIN
    gRetained : DINT := 6;
END_VAR
VAR_GLOBAL PERSISTENT
    gPersisted : DINT := 7;
END_VAR

PROGRAM Restart
VAR
    aOut AT %QW0 : INT := 8000;     (* 8.0 on %QW0 *)
    hOut AT %QW2 : INT := 6000;     (* 6.0 on %QW2 *)
    dOut AT %QW4 : INT := 5000;     (* 9.5 on %QW4 *)
    enable AT %QX6.0 : BOOL := TRUE;
    scans : DINT;                   (* scans since the program started *)
    setpoint : REAL := 1.5;         (* an initial value a restart gives back *)
    counter : FB_Counter;
    pair : ARRAY[0..1] OF FB_Counter;   (* instances in an array *)
    isFirst : BOOL := TRUE;         (* the usual first-cycle flag *)
    task : GETCURTASKINDEX;
    taskFirstCycle : BOOL;          (* Tc2_System's FirstCycle of this scan's task *)
    taskCycleCount : UDINT;
END_VAR
VAR RETAIN
    retained : DINT;
    starts : INT;                   (* first cycles seen: the program's starts *)
    heldCounter : FB_Counter;       (* an instance declared RETAIN: kept whole *)
END_VAR
VAR PERSISTENT
    persisted : DINT;
    taskFirstCycles : INT;          (* scans Tc2_System called a first cycle *)
END_VAR
task();
taskFirstCycle := TwinCAT_SystemInfoVarList._TaskInfo[task.index].FirstCycle;
taskCycleCount := TwinCAT_SystemInfoVarList._TaskInfo[task.index].CycleCount;
IF taskFirstCycle THEN
    taskFirstCycles := taskFirstCycles + 1;
END_IF
IF isFirst THEN
    starts := starts + 1;
    isFirst := FALSE;
END_IF
scans := scans + 1;
retained := retained + 1;
persisted := persisted + 1;
gPlain := gPlain + 1;
gRetained := gRetained + 1;
gPersisted := gPersisted + 1;
counter();
heldCounter();
pair[0]();
pair[1]();
END_PROGRAM

CONFIGURATION Plc
    RESOURCE Cpu ON PLC
        TASK Fast (INTERVAL := T#10ms, PRIORITY := 0);
        PROGRAM Restart WITH Fast : Restart;
    END_RESOURCE
END_CONFIGURATION
