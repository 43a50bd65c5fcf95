(*
    simulation.st
    The paper's own method (its figure 7b): the winder simulated in the PLC, in the timed
    interrupt, next to the unchanged control software.

    Every 10 ms interrupt:
      1. the drive: the S-curve generator makes the windup speed reference v2ref from the
         PLC's drive commands (MachineControl's gDriveRun, gDriveEnable and the speed
         setpoint through its D/A counts);
      2. the plant: one RK4 step of Δt = Ts = 10 ms of equations (8)-(12), with the E/P
         voltage held (the D/A's zero-order hold);
      3. every N = 5 interrupts: the discrete-time sampler. The plant values go through
         the A/D model (counts, rounded, clamped) into the regulator, FB_TensionControl,
         the same code that runs on the machine's I/O in the Control task; its E/P
         command goes through the D/A model and is held for the next N steps.

    The signal path to the hardware is broken as the paper describes: nothing here is
    located except the E-stop circuit, which the operator's desk still drives.
*)

(* The A/D converter of the simulation: engineering value -> counts, the line
   0..range -> 0..32767 rounded to the nearest count and clamped, as the machine's analog
   input channels convert (st_runtime/io/adc.py; REAL_TO_INT rounds a half to even, the
   channel upward, a difference of one count at exact halves only). Kept to two calls:
   this runs in the interrupt, where every call costs the PLC time. *)
FUNCTION AD_Counts : INT
VAR_INPUT
    value : REAL;                 (* engineering value, the range's unit *)
    range : REAL;                 (* engineering value at full scale *)
END_VAR
    AD_Counts := REAL_TO_INT(LIMIT(0.0, value / range, 1.0) * 32767.0);
END_FUNCTION

(* The D/A converter of the simulation: counts -> engineering value (0..32767 -> 0..range). *)
FUNCTION DA_Value : REAL
VAR_INPUT
    raw   : INT;                  (* counts written by the program, 0..32767 *)
    range : REAL;                 (* engineering value at full scale *)
END_VAR
    DA_Value := INT_TO_REAL(raw) * range / 32767.0;
END_FUNCTION

PROGRAM PaperSimulation
VAR
    diEStopOk     AT %IX8.2 : BOOL;  (* E-stop circuit healthy (normally closed) *)
    drive         : FB_SCurve;       (* the windup drive's speed reference generator *)
    winder        : FB_WinderModel;  (* equations (8)-(12), RK4 *)
    regulator     : FB_TensionControl;
    speedSetpoint : FB_AnalogOut;    (* the PLC's speed setpoint D/A, as MachineControl has it *)
    epVoltage     : REAL;            (* V, the E/P voltage held between regulator calls *)
    phase         : UINT;            (* interrupts since the last sample, 0..N-1 *)
    started       : BOOL;            (* the first interrupt has run *)
END_VAR
VAR CONSTANT
    N  : UINT := 5;                  (* interrupts per control sample: 50 ms / 10 ms *)
    TS : REAL := 0.01;               (* s, the interrupt period (configuration.st) = Δt *)
    PRESSURE_RANGE_PA : REAL := 600000.0;  (* Pa, PRESSURE_RANGE in the plant's unit *)
END_VAR
    (* At time zero the plant is at its initial state (standstill, no tension): the
       first integration step is the one that ends at the second interrupt. *)
    IF started THEN
        speedSetpoint(value := hmiSpeedSetpoint, engMin := 0.0, engMax := SPEED_RANGE,
                      rawMax := RAW_FULL_SCALE);
        drive(run := gDriveRun, target := REAL_TO_LREAL(DA_Value(speedSetpoint.raw, SPEED_RANGE)),
              estop := NOT gDriveEnable, dt := REAL_TO_LREAL(TS));
        winder(V := epVoltage, v2ref := LREAL_TO_REAL(drive.v), dt := TS);
    END_IF
    started := TRUE;

    IF phase = 0 THEN
        regulator(tensionRaw := AD_Counts(winder.t1, TENSION_RANGE),
                  speedRaw := AD_Counts(winder.v2, SPEED_RANGE),
                  pressureRaw := AD_Counts(winder.p, PRESSURE_RANGE_PA),
                  speedRefRaw := AD_Counts(LREAL_TO_REAL(drive.v), SPEED_RANGE),
                  eStop := NOT diEStopOk OR hmiEStop,
                  runCommand := gDriveRun,
                  manualMode := gManualMode);
        gStartPermitted := regulator.startPermitted;
        epVoltage := DA_Value(regulator.epVoltageRaw, EP_VOLTAGE_MAX);
    END_IF
    phase := phase + 1;
    IF phase >= N THEN
        phase := 0;
    END_IF
END_PROGRAM
