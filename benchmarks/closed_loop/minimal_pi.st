(*
    minimal_pi.st - the closed-loop benchmark's like-for-like project: the hand-written
    loop of ../closed_loop.py in ST. The same PI regulator (Kp 0.001 V/N, Ki 2 1/s,
    0..10 V with anti-windup, a 2 V hold at standstill) every 50 ms, the plant stepped
    in the 10 ms interrupt, the drive run from 10 s to 130 s. Only the A/D and D/A
    quantisation (16-bit words) differ from the hand-written loop.
*)
PROGRAM Tick
VAR
    count : UDINT;        (* something for the plant task to run *)
END_VAR
    count := count + 1;
END_PROGRAM

PROGRAM Regulator
VAR
    tensionRaw AT %IW0 : INT;
    speedRaw   AT %IW2 : INT;
    voltsRaw   AT %QW0 : INT;
    driveRun   AT %QX8.0 : BOOL;
    scans      : UDINT;
    tension    : REAL;
    speed      : REAL;
    error      : REAL;
    prop       : REAL;
    integral   : REAL := 2.0;
    volts      : REAL := 2.0;
END_VAR
VAR CONSTANT
    KP : REAL := 0.001;
    KI : REAL := 2.0;
    TS : REAL := 0.05;
END_VAR
    scans := scans + 1;
    driveRun := scans > 200 AND scans <= 2600;       (* 10 s .. 130 s *)
    tension := INT_TO_REAL(tensionRaw) * (2000.0 / 32767.0);
    speed := INT_TO_REAL(speedRaw) * (50.0 / 32767.0);
    IF speed > 0.2 THEN                              (* regulating while the web moves *)
        error := 800.0 - tension;
        prop := KP * error;
        integral := LIMIT(-prop, integral + KP * KI * TS * error, 10.0 - prop);
        volts := LIMIT(0.0, prop + integral, 10.0);
    ELSE
        volts := 2.0;                                (* standstill hold *)
        integral := 2.0;
    END_IF
    voltsRaw := REAL_TO_INT(volts * 3276.7);
END_PROGRAM

CONFIGURATION MinimalPi
    RESOURCE PLC ON CPU
        TASK Interrupt (INTERVAL := T#10ms, PRIORITY := 0);
        TASK Control (INTERVAL := T#50ms, PRIORITY := 1);
        PROGRAM Simulation WITH Interrupt : Tick;
        PROGRAM PI WITH Control : Regulator;
    END_RESOURCE
END_CONFIGURATION
