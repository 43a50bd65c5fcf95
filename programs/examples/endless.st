(* An endless loop in a 10 ms task (docs/tasks.md): the watchdog ends it at the same
   statement every run.
       stplc run programs/examples/endless.st --duration 1s --cpu paper-plc --task-watchdog Cyc=50ms:3 *)
PROGRAM Main
VAR
    i : DINT;
    done : BOOL;        (* never set: the loop waits for ever *)
END_VAR
WHILE NOT done DO
    i := i + 1;
END_WHILE
END_PROGRAM

CONFIGURATION C
RESOURCE R ON PLC
    TASK Cyc (INTERVAL := T#10ms, PRIORITY := 1);
    PROGRAM P WITH Cyc : Main;
END_RESOURCE
END_CONFIGURATION
