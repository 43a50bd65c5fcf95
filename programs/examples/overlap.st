(* Two located outputs over the same bits (docs/tasks.md, the I/O image): each is a copy
   that meets the other only at the scan's start and end, where CODESYS has one memory.
   `stplc check` warns (W006).
       stplc run programs/examples/overlap.st --duration 40ms --dump-json *)
PROGRAM Main
VAR
    qb AT %QB0 : BYTE;
    qx3 AT %QX0.3 : BOOL;
    qw AT %QW0 : WORD;
    seen : ARRAY[1..4] OF WORD;     (* qw as each of the first four scans reads it *)
    scans : INT;
END_VAR
scans := scans + 1;
qb := 16#F0;
qx3 := TRUE;
IF scans <= 4 THEN
    seen[scans] := qw;
END_IF
END_PROGRAM

CONFIGURATION C
RESOURCE R ON PLC
    TASK Cyc (INTERVAL := T#10ms, PRIORITY := 1);
    PROGRAM Main WITH Cyc : Main;
END_RESOURCE
END_CONFIGURATION
