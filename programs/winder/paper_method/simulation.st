(*
    simulation.st
    The paper's own method (its figure 7b): the winder simulated in the PLC, in the timed
    interrupt, next to the unchanged control software.

    Every 10 ms interrupt:
      1. the drive: the S-curve generator makes the windup speed reference v2ref from the
         regulator's drive commands (run, enable and the line speed reference through
         its D/A counts);
      2. the plant: one RK4 step of Δt = Ts = 10 ms of equations (8)-(12), with the E/P
         voltage held (the D/A's zero-order hold);
      3. every N = 5 interrupts: the discrete-time sampler. The plant values go through
         the A/D model (counts, rounded, clamped) and the unwind encoder's counter to
         the regulator, FB_TensionControl, the same code that runs on the machine's I/O,
         in its Control task (PaperControl); its outputs go through the D/A model and
         are held between its scans.

    The signal path to the hardware is broken as the paper describes: nothing here is
    located except the E-stop circuit, which the operator's desk still drives.
*)

(* The A/D converter of the simulation: engineering value -> counts, the line
   0..range -> 0..rawMax rounded to the nearest count and clamped, as the machine's analog
   input channels convert (st_runtime/io/adc.py; REAL_TO_INT rounds a half to even, the
   channel upward, a difference of one count at exact halves only). *)
FUNCTION AD_Counts : INT
VAR_INPUT
    value  : REAL;                (* engineering value, the range's unit *)
    range  : REAL;                (* engineering value at rawMax *)
    rawMax : INT := 32767;        (* counts at full scale *)
END_VAR
    AD_Counts := REAL_TO_INT(LIMIT(0.0, value / range, 1.0) * INT_TO_REAL(rawMax));
END_FUNCTION

(* The D/A converter of the simulation: counts -> engineering value (0..32767 -> 0..range). *)
FUNCTION DA_Value : REAL
VAR_INPUT
    raw   : INT;                  (* counts written by the program, 0..32767 *)
    range : REAL;                 (* engineering value at full scale *)
END_VAR
    DA_Value := INT_TO_REAL(raw) * range / 32767.0;
END_FUNCTION

(* The simulated field: what the simulation's A/D and encoder give the regulator, and
   what the regulator's outputs give the simulation's D/A and drive. *)
VAR_GLOBAL
    gSimInputs  : ST_WinderInputs;    (* PaperSimulation, at each sample instant *)
    gSimOutputs : ST_WinderOutputs;   (* PaperControl *)
END_VAR

PROGRAM PaperSimulation
VAR
    diEStopOk     AT %IX8.2 : BOOL;  (* E-stop circuit healthy (normally closed) *)
    drive         : FB_SCurve := (runLimits := (vMax := 25.0, aMax := 2.0, jMax := 4.0));
                                     (* the windup drive's ramp-function generator, set
                                        above the PLC's line ramp, as in ../stplc.toml *)
    winder        : FB_WinderModel;  (* equations (8)-(12), RK4 *)
    inputs        : ST_WinderInputs; (* the sample being taken *)
    encoderPosition : LREAL;         (* counts of the unwind encoder, 0..65536 *)
    unwindSpeedLast : LREAL;         (* rad/s, the unwind's speed at the previous step *)
    phase         : UINT;            (* interrupts since the last sample, 0..N-1 *)
    started       : BOOL;            (* the first interrupt has run *)
END_VAR
VAR CONSTANT
    N  : UINT := 5;                  (* interrupts per control sample: 50 ms / 10 ms *)
    TS : REAL := 0.01;               (* s, the interrupt period (configuration.st) = Δt *)
    PRESSURE_RANGE_PA : REAL := 1.0E6;     (* Pa, PRESSURE_RANGE in the plant's unit *)
    COUNTS_PER_RAD : LREAL := 651.8986469; (* the unwind encoder, 4096 per revolution *)
END_VAR
    (* At time zero the plant is at its initial state (standstill, no tension): the
       first integration step is the one that ends at the second interrupt. The D/A
       holds the regulator's last outputs. *)
    IF started THEN
        drive(run := gSimOutputs.bDriveRun,
              target := REAL_TO_LREAL(DA_Value(gSimOutputs.nSpeedSetpoint, SPEED_RANGE)),
              estop := NOT gSimOutputs.bDriveEnable, dt := REAL_TO_LREAL(TS));
        winder(V := DA_Value(gSimOutputs.nEPVoltage, EP_VOLTAGE_MAX),
               v2ref := LREAL_TO_REAL(drive.v), dt := TS);
        (* The encoder channel's integration (st_runtime/io/encoder.py): the trapezoid
           between the speeds of consecutive steps, then the count rounded to nearest. *)
        encoderPosition := encoderPosition + 0.5 * (unwindSpeedLast + REAL_TO_LREAL(winder.v1 / winder.R1))
                           * REAL_TO_LREAL(TS) * COUNTS_PER_RAD;
        unwindSpeedLast := REAL_TO_LREAL(winder.v1 / winder.R1);
        IF encoderPosition >= 65536.0 THEN
            encoderPosition := encoderPosition - 65536.0;
        ELSIF encoderPosition < 0.0 THEN
            encoderPosition := encoderPosition + 65536.0;
        END_IF
    END_IF
    started := TRUE;

    IF phase = 0 THEN
        inputs.nTension := AD_Counts(winder.t1, TENSION_RANGE);
        inputs.nSpeed := AD_Counts(winder.v2, SPEED_RANGE);
        inputs.nPressure := AD_Counts(winder.p, PRESSURE_RANGE_PA, PRESSURE_RAW_MAX);
        inputs.nSpeedRef := AD_Counts(LREAL_TO_REAL(drive.v), SPEED_RANGE);
        inputs.nUnwindCount := DINT_TO_UINT(TRUNC(encoderPosition + 0.5));
        inputs.bEStopOk := diEStopOk;
        gSimInputs := inputs;
    END_IF
    phase := phase + 1;
    IF phase >= N THEN
        phase := 0;
    END_IF
END_PROGRAM


(* The regulator in its Control task, unchanged, on the simulated field. *)
PROGRAM PaperControl
VAR
    control   : FB_TensionControl;
    cycleTime : TIME;                (* this task's period, read at the first scan *)
END_VAR
    IF cycleTime = T#0s THEN
        cycleTime := F_TaskCycleTime();
    END_IF
    control(inputs := gSimInputs, settings := gSettings, params := gParams,
            sampleTime := cycleTime);
    gSimOutputs := control.outputs;
    gStatus := control.status;
    F_ShowStatus(gStatus);
END_PROGRAM
