(* A scan counter with an on-delay timer, run without a CONFIGURATION: every PROGRAM is
   instanced once under its own name and scanned every 10 ms (docs/running.md).
       stplc run programs/examples/counter.st --cycles 6 --dump-json *)
VAR_GLOBAL
    gTotal : DINT;                (* ten more at every scan *)
END_VAR

PROGRAM Main
VAR
    count : INT;                  (* scans so far *)
    t : TON;                      (* started in the first scan *)
    done : BOOL;                  (* TRUE once t has run its 50 ms *)
    setpoint : REAL := 500.0;     (* written from outside, as an HMI would *)
    level : REAL;                 (* the setpoint, clamped to 0..1000 *)
END_VAR
count := count + 1;
gTotal := gTotal + 10;
t(IN := TRUE, PT := T#50ms);
done := t.Q;
level := LIMIT(0.0, setpoint, 1000.0);
END_PROGRAM
