(*
    tension_regulator.st
    Winder rebuild: unwind brake tension regulator.

    The unwind parent roll is held back by a mechanical brake whose pneumatic airbags are
    fed by a voltage-to-pressure transducer (E/P). Brake torque is roughly proportional to
    the airbag pressure, so the regulator sets web tension by setting the E/P voltage:

        load cell (%IW0) --> FB_AnalogIn --> FB_TensionPI --> FB_AnalogOut --> E/P (%QW0)

    The program runs in the Control task every 50 ms. In the simulation this is N = 5
    periods of the 10 ms timed interrupt in which the plant model is integrated, so the
    load cell is seen through a discrete-time sampler and the E/P voltage through a
    zero-order hold, exactly as on the real machine.

    Units: tension N, speed m/s, acceleration m/s2, pressure kPa, E/P signal V, time s.
*)

(* Machine state, derived from the windup speed and the run command (see TensionControl). *)
{attribute 'qualified_only'}
{attribute 'strict'}
TYPE E_MachineState :
(
    Stopped := 0,       (* web at standstill: brake held at the standstill voltage *)
    Accelerating,       (* run commanded and windup speed rising *)
    Running,            (* run commanded, speed steady *)
    Decelerating,       (* normal stop or speed reduction: deceleration step applied *)
    EStop               (* emergency stop: full brake until standstill and reset *)
);
END_TYPE

(* Regulator mode as requested on the HMI and as actually in effect. *)
{attribute 'qualified_only'}
{attribute 'strict'}
TYPE E_RegulatorMode :
(
    Manual := 0,        (* E/P voltage set by the operator *)
    Auto                (* E/P voltage set by the tension PI *)
);
END_TYPE

(* The scaling of the field signals, in one place. Each range is the engineering value
   at the converter's full scale (0..32767 counts = 0..range); the plant's channel tables
   (stplc.toml) model the same transmitters. *)
VAR_GLOBAL CONSTANT
    RAW_FULL_SCALE  : INT := 32767;   (* counts at the top of every analog range *)
    TENSION_RANGE   : REAL := 2000.0; (* N at full scale of the load cell (%IW0) *)
    SPEED_RANGE     : REAL := 50.0;   (* m/s at full scale of the speed signals (%IW2,
                                         %IW6) and of the speed setpoint to the drive (%QW2) *)
    PRESSURE_RANGE  : REAL := 600.0;  (* kPa at full scale of the pressure transmitter (%IW4) *)
    EP_VOLTAGE_MAX  : REAL := 10.0;   (* V at full scale of the E/P input (%QW0) *)
    (* Limits of the operator's and the engineering screen's settings (MachineControl). *)
    TENSION_SP_MAX  : REAL := 1800.0; (* N, highest setpoint, kept below load cell full scale *)
    SPEED_SP_MAX    : REAL := 25.0;   (* m/s, the winder's top speed *)
    KP_MAX          : REAL := 0.1;    (* V/N, guards against a mistyped gain *)
    KI_MAX          : REAL := 10.0;   (* 1/s, Ki * Ts = 0.5 at 50 ms: beyond this the
                                         difference equation no longer approximates the PI *)
    DECEL_STEP_MAX  : REAL := 5.0;    (* V, half the E/P range *)
    (* The Control task interval. FB_TensionControl integrates with it, so it must equal
       the INTERVAL of the task that runs the regulator (configuration.st). *)
    CONTROL_PERIOD  : TIME := T#50ms;
END_VAR

(* Signals between the main task (MachineControl) and the Control task (TensionControl).
   Each has one writer. *)
VAR_GLOBAL
    gDriveRun      : BOOL;            (* run command given to the drive (MachineControl) *)
    gDriveEnable   : BOOL;            (* enable given to the drive; FALSE = quick stop
                                         (MachineControl) *)
    gManualMode    : BOOL;            (* MANUAL chosen by the mode logic (MachineControl) *)
    gStartPermitted : BOOL;           (* the regulator is ready for a start (TensionControl) *)
END_VAR


(* ======================================================================================
   FB_AnalogIn: A/D counts -> engineering value, clamped, with signal supervision.
   The transmitters are 4..20 mA (live zero): 4 mA reads rawMin, 20 mA reads rawMax.
   ====================================================================================== *)
FUNCTION_BLOCK FB_AnalogIn
VAR_INPUT
    raw         : INT;            (* counts from the A/D converter *)
    engMin      : REAL;           (* engineering value at rawMin, caller's unit *)
    engMax      : REAL;           (* engineering value at rawMax, caller's unit *)
    rawMin      : INT := 0;       (* counts at the bottom of the range (4 mA) *)
    rawMax      : INT := 32767;   (* counts at the top of the range; also the converter's
                                     saturation code *)
    faultMargin : INT := 328;     (* counts (about 1 % of span) allowed below rawMin before
                                     it counts as a wire break *)
END_VAR
VAR_OUTPUT
    value       : REAL;           (* engineering value, clamped to engMin..engMax *)
    fault       : BOOL;           (* wire break, over-range or bad configuration *)
END_VAR
VAR_TEMP
    rawClamped  : INT;            (* counts, raw limited to rawMin..rawMax *)
END_VAR
    IF rawMax <= rawMin THEN
        (* No usable span: report it rather than divide by zero. *)
        value := engMin;
        fault := TRUE;
    ELSE
        (* The differences in integer arithmetic (the 32-bit register, no overflow),
           then two conversions: every call costs a PLC scan time in the interrupt. *)
        rawClamped := LIMIT(rawMin, raw, rawMax);
        value := engMin + DINT_TO_REAL(rawClamped - rawMin) * (engMax - engMin)
                 / DINT_TO_REAL(rawMax - rawMin);
        (* Below the live zero: a lost loop current reads far below 0, while a few counts
           of offset at zero load (slack web at standstill) are normal, hence the margin.
           At the top code the converter is saturated and the true value is unknown; the
           ranges are sized so that normal operation stays below full scale. *)
        fault := raw < rawMin - faultMargin OR raw >= rawMax;
    END_IF
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_AnalogOut: engineering value -> D/A counts, clamped to the output range.
   ====================================================================================== *)
FUNCTION_BLOCK FB_AnalogOut
VAR_INPUT
    value   : REAL;           (* engineering value, caller's unit *)
    engMin  : REAL;           (* engineering value at rawMin *)
    engMax  : REAL;           (* engineering value at rawMax *)
    rawMin  : INT := 0;       (* counts at the bottom of the range *)
    rawMax  : INT := 32767;   (* counts at the top of the range *)
END_VAR
VAR_OUTPUT
    raw     : INT;            (* counts for the D/A converter *)
END_VAR
VAR_TEMP
    clamped : REAL;           (* value limited to engMin..engMax *)
END_VAR
    IF engMax <= engMin THEN
        raw := rawMin;
    ELSE
        (* Clamping first keeps the product inside the INT range, so REAL_TO_INT (which
           rounds to nearest) can never overflow. *)
        clamped := LIMIT(engMin, value, engMax);
        raw := rawMin + REAL_TO_INT((clamped - engMin) / (engMax - engMin)
                                    * DINT_TO_REAL(rawMax - rawMin));
    END_IF
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_RateLimiter: moves its output towards a target at a limited rate, so a change of
   setpoint or feed-forward reaches the E/P as a ramp, not as a step.
   ====================================================================================== *)
FUNCTION_BLOCK FB_RateLimiter
VAR_INPUT
    target     : REAL;        (* value to move towards, caller's unit *)
    rate       : REAL;        (* maximum rate of change, caller's unit per s, >= 0 *)
    sampleTime : TIME;        (* period of the task that calls this block *)
    track      : BOOL;        (* TRUE: output follows trackValue at once (initialise) *)
    trackValue : REAL;        (* value to follow while track is TRUE, caller's unit *)
END_VAR
VAR_OUTPUT
    out        : REAL;        (* rate-limited value, caller's unit *)
END_VAR
VAR_TEMP
    maxStep    : REAL;        (* largest change allowed in this call, caller's unit *)
END_VAR
    IF track THEN
        out := trackValue;
    ELSE
        (* A negative rate would invert the LIMIT bounds; treat it as "hold". *)
        maxStep := MAX(rate, 0.0) * MAX(TIME_TO_REAL(sampleTime) / 1000.0, 0.0);
        out := LIMIT(out - maxStep, target, out + maxStep);
    END_IF
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_TensionPI: discrete PI tension regulator with output limits, anti-windup,
   AUTO / MANUAL / TRACK modes with bumpless transfer, and the deceleration step.

   Form (proportional gain applied to both terms, Ki as reset rate in 1/s):

       u(k) = P(k) + I(k) + FF(k)
       P(k) = Kp * e(k)                          e = setpoint - actual   (N)
       I(k) = I(k-1) + Kp * Ki * Ts * e(k)       Kp in V/N, Ki in 1/s, Ts in s

   i.e. u = Kp * (e + Ki * integral(e) dt), the integral time is Ti = 1/Ki. With the
   paper's simulation gains Kp = 0.001 V/N and Ki = 2 1/s a 100 N error gives 0.1 V at once
   and a further 0.2 V every second it persists.

   Anti-windup: I is clamped to the headroom that P and FF leave inside outMin..outMax, so
   u never leaves the limits and the integrator stops growing as soon as the output
   saturates; it resumes integrating the moment the error changes sign.

   Priority of modes: track > manual > auto.
     track  : output = trackValue (E-stop brake, standstill hold chosen by the program).
     manual : output = manualValue (HMI). On entering MANUAL with manualTrack set, the
              manual value is first set to the present output, so the change is bumpless.
     auto   : PI law above.
   In track and manual the integrator is set to out - P - FF every scan, so the first
   AUTO scan reproduces the last output and the transfer back to AUTO is bumpless too.
   ====================================================================================== *)
FUNCTION_BLOCK FB_TensionPI
VAR_INPUT
    setpoint     : REAL;          (* N, tension setpoint (already ramped) *)
    actual       : REAL;          (* N, measured tension *)
    sampleTime   : TIME;          (* period of the calling task; Ts of the difference equation *)
    kp           : REAL := 0.001; (* V/N, proportional gain *)
    ki           : REAL := 2.0;   (* 1/s, integral gain (reset rate) on the P output *)
    outMin       : REAL := 0.0;   (* V, lowest E/P voltage *)
    outMax       : REAL := 10.0;  (* V, highest E/P voltage *)
    manual       : BOOL;          (* TRUE: MANUAL mode *)
    manualTrack  : BOOL := TRUE;  (* TRUE: on entering MANUAL, start from the present output *)
    track        : BOOL;          (* TRUE: output forced to trackValue (highest priority) *)
    trackValue   : REAL;          (* V, forced output *)
    decelerating : BOOL;          (* TRUE while the machine decelerates *)
    decelStep    : REAL;          (* V, feed-forward added to the output while decelerating *)
    decelRate    : REAL := 1.0;   (* V/s, rate at which the deceleration step is ramped *)
END_VAR
VAR_IN_OUT
    manualValue  : REAL;          (* V, operator's manual voltage; written on entering MANUAL *)
END_VAR
VAR_OUTPUT
    out          : REAL;          (* V, E/P command *)
    error        : REAL;          (* N, setpoint - actual *)
END_VAR
VAR
    integral     : REAL;          (* V, integrator state I *)
    manualLast   : BOOL;          (* MANUAL was in effect in the previous call *)
    decelFF      : FB_RateLimiter; (* ramps the deceleration step in and out *)
END_VAR
VAR_TEMP
    ts           : REAL;          (* s, sample time *)
    pTerm        : REAL;          (* V, proportional part *)
    ff           : REAL;          (* V, deceleration feed-forward in effect *)
END_VAR
    ts := MAX(TIME_TO_REAL(sampleTime) / 1000.0, 0.0);   (* TIME_TO_REAL gives ms *)
    error := setpoint - actual;
    pTerm := kp * error;

    (* The paper's post-commissioning fix: more brake pressure while the winder stops, so
       tension does not sag when the windup slows faster than the unwind's inertia lets
       it. The step is ramped so that it is not a discontinuity on the E/P itself. It
       keeps ramping in every mode: in MANUAL/track it only enters the integrator
       tracking, which keeps the later return to AUTO bumpless. *)
    decelFF(target := SEL(decelerating, 0.0, decelStep), rate := decelRate,
            sampleTime := sampleTime, track := FALSE, trackValue := 0.0);
    ff := decelFF.out;

    IF track THEN
        out := LIMIT(outMin, trackValue, outMax);
    ELSIF manual THEN
        IF manualTrack AND NOT manualLast THEN
            (* out still holds the output of the previous call *)
            manualValue := out;
        END_IF
        (* Written back so the HMI shows the voltage really applied. *)
        manualValue := LIMIT(outMin, manualValue, outMax);
        out := manualValue;
    ELSE
        integral := integral + kp * ki * ts * error;
        integral := LIMIT(outMin - pTerm - ff, integral, outMax - pTerm - ff);
        out := LIMIT(outMin, pTerm + integral + ff, outMax);
    END_IF

    IF track OR manual THEN
        (* Integrator tracking: the value that makes the AUTO law give today's output. *)
        integral := out - pTerm - ff;
    END_IF
    (* Entering MANUAL from track (e.g. E-stop reset with MANUAL selected) also counts as
       entering MANUAL, so the operator starts from the voltage actually applied. *)
    manualLast := manual AND NOT track;
END_FUNCTION_BLOCK




(* ======================================================================================
   FB_TensionControl: the unwind tension regulator, from converter counts to converter
   counts: signal processing, machine state, setpoint ramp, standstill hold, E-stop,
   PI, deviation alarm, and the displays of the HMI.

   It is a function block, not the program itself, so the same code runs in both
   configurations of the project: on the machine's I/O (TensionControl, Control task,
   configuration.st) and inside the timed interrupt next to the ST simulation of the
   winder, called every N interrupts (paper_method/, the paper's figure 7b).
   ====================================================================================== *)
FUNCTION_BLOCK FB_TensionControl
VAR_INPUT
    tensionRaw     : INT;             (* load cell amplifier, counts (0..2000 N) *)
    speedRaw       : INT;             (* windup surface speed, counts (0..50 m/s) *)
    pressureRaw    : INT;             (* brake airbag pressure, counts (0..600 kPa) *)
    speedRefRaw    : INT;             (* the drive's speed reference, counts (0..50 m/s) *)
    eStop          : BOOL;            (* TRUE: emergency stop (circuit open or HMI) *)
    runCommand     : BOOL;            (* TRUE: the drive is commanded to run *)
    manualMode     : BOOL;            (* TRUE: MANUAL chosen by the mode logic *)
END_VAR
VAR_OUTPUT
    epVoltageRaw   : INT;             (* E/P transducer command, counts (0..10 V) *)
    startPermitted : BOOL;            (* at standstill with the brake at its hold voltage *)
END_VAR
VAR
    (* ---- signal processing ---- *)
    aiTension      : FB_AnalogIn;
    aiSpeed        : FB_AnalogIn;
    aiPressure     : FB_AnalogIn;
    aiSpeedRef     : FB_AnalogIn;
    aoEP           : FB_AnalogOut;
    tensionFaultDelay : TON;          (* debounces the load cell fault *)
    speedLast      : REAL;            (* m/s, windup speed of the previous call *)
    windupAccel    : REAL;            (* m/s2, filtered windup acceleration *)
    initDone       : BOOL;            (* first call handled *)

    (* ---- regulation ---- *)
    machineState   : E_MachineState := E_MachineState.EStop; (* power-up: E-stop *)
    manualSelected : BOOL;            (* MANUAL in effect *)
    regulating     : BOOL;            (* PI in AUTO and the web moving *)
    holdActive     : BOOL;            (* output held at the standstill voltage *)
    trackVoltage   : REAL;            (* V, forced output for the PI's track mode *)
    setpointRamp   : FB_RateLimiter;
    holdRamp       : FB_RateLimiter;
    tensionPI      : FB_TensionPI;
    deviationTimer : TON;
END_VAR
VAR_TEMP
    ts             : REAL;            (* s, the call period *)
END_VAR
VAR CONSTANT
    (* Emergency stop: full brake. The unwind parent roll weighs tonnes and spins freely;
       if it is not braked hard it overruns the stopping windup and throws slack paper
       into the machine. Stopping the roll matters more than the web, which may break. *)
    ESTOP_VOLTAGE   : REAL := 10.0;   (* V, full airbag pressure *)
    HOLD_REACHED    : REAL := 0.05;   (* V, the hold ramp has arrived within this *)
    ZERO_SPEED      : REAL := 0.1;    (* m/s, below this the web is at standstill *)
    MOVING_SPEED    : REAL := 0.2;    (* m/s, above this it moves (hysteresis to ZERO_SPEED) *)
    ACCEL_ON        : REAL := 0.05;   (* m/s2, acceleration that starts Accel/Decel *)
    ACCEL_OFF       : REAL := 0.02;   (* m/s2, acceleration below which speed is steady *)
    ACCEL_FILTER    : REAL := 0.5;    (* s, time constant of the acceleration filter *)
END_VAR

    ts := TIME_TO_REAL(CONTROL_PERIOD) / 1000.0;         (* TIME_TO_REAL gives ms *)

    (* ---------------------------------------------------------------- inputs *)
    aiTension(raw := tensionRaw, engMin := 0.0, engMax := TENSION_RANGE, rawMax := RAW_FULL_SCALE);
    aiSpeed(raw := speedRaw, engMin := 0.0, engMax := SPEED_RANGE, rawMax := RAW_FULL_SCALE);
    aiPressure(raw := pressureRaw, engMin := 0.0, engMax := PRESSURE_RANGE, rawMax := RAW_FULL_SCALE);
    aiSpeedRef(raw := speedRefRaw, engMin := 0.0, engMax := SPEED_RANGE, rawMax := RAW_FULL_SCALE);
    hmiTension := aiTension.value;
    hmiSpeed := aiSpeed.value;
    hmiPressure := aiPressure.value;
    hmiSpeedReference := aiSpeedRef.value;

    (* A single bad sample must not throw the regulator into MANUAL: 4 scans. *)
    tensionFaultDelay(IN := aiTension.fault, PT := T#200ms);
    hmiTensionSensorFault := tensionFaultDelay.Q;
    hmiSpeedSensorFault := aiSpeed.fault;
    hmiPressureSensorFault := aiPressure.fault;

    (* Windup acceleration from the speed difference, low-pass filtered because one count
       of speed (1.5 mm/s) over 50 ms is already 0.03 m/s2. *)
    IF NOT initDone THEN
        speedLast := hmiSpeed;
        initDone := TRUE;
    END_IF
    windupAccel := windupAccel + ts / (ACCEL_FILTER + ts)
                   * ((hmiSpeed - speedLast) / ts - windupAccel);
    speedLast := hmiSpeed;

    (* ---------------------------------------------------------------- machine state *)
    hmiEStopActive := eStop;
    IF eStop THEN
        machineState := E_MachineState.EStop;
    ELSIF NOT hmiSpeedSensorFault THEN
        (* With the speed signal lost the state is frozen (E-stop still acts): guessing
           "standstill" from a clamped 0 m/s could release the brake of a turning roll. *)
        CASE machineState OF
        E_MachineState.EStop:
            (* Leave only at standstill and with run removed: no restart straight out of
               an emergency stop. Full brake is kept until then. *)
            IF NOT runCommand AND hmiSpeed < ZERO_SPEED THEN
                machineState := E_MachineState.Stopped;
            END_IF
        E_MachineState.Stopped:
            (* Regulation starts when the web really moves: at standstill a friction brake
               cannot change the tension and the integrator would only wind up. *)
            IF hmiSpeed > MOVING_SPEED THEN
                IF runCommand THEN
                    machineState := E_MachineState.Accelerating;
                ELSE
                    machineState := E_MachineState.Decelerating; (* coasting, no run *)
                END_IF
            END_IF
        E_MachineState.Accelerating, E_MachineState.Running, E_MachineState.Decelerating:
            (* Between ACCEL_OFF and ACCEL_ON the state is kept, so noise cannot make it
               chatter. *)
            IF hmiSpeed < ZERO_SPEED THEN
                machineState := E_MachineState.Stopped;
            ELSIF NOT runCommand OR windupAccel < -ACCEL_ON THEN
                machineState := E_MachineState.Decelerating;
            ELSIF windupAccel > ACCEL_ON THEN
                machineState := E_MachineState.Accelerating;
            ELSIF ABS(windupAccel) < ACCEL_OFF THEN
                machineState := E_MachineState.Running;
            END_IF
        END_CASE
    END_IF
    hmiMachineState := machineState;

    (* ---------------------------------------------------------------- mode
       A load cell fault forces MANUAL at once; the mode logic (MachineControl) latches it
       until the operator acts. *)
    manualSelected := manualMode OR hmiTensionSensorFault;
    IF manualSelected THEN
        hmiRegulatorMode := E_RegulatorMode.Manual;
    ELSE
        hmiRegulatorMode := E_RegulatorMode.Auto;
    END_IF

    regulating := NOT manualSelected
                  AND (machineState = E_MachineState.Accelerating
                       OR machineState = E_MachineState.Running
                       OR machineState = E_MachineState.Decelerating);

    (* ---------------------------------------------------------------- setpoint
       While the PI is not regulating, the ramped setpoint follows the measured tension:
       when it takes over it starts with zero error and then ramps to the operator's
       setpoint, so neither the start nor a return to AUTO kicks the brake. *)
    setpointRamp(target := hmiTensionSetpoint, rate := parTensionRampRate,
                 sampleTime := CONTROL_PERIOD, track := NOT regulating, trackValue := hmiTension);
    hmiTensionSetpointRamp := setpointRamp.out;

    (* ---------------------------------------------------------------- forced output
       At standstill in AUTO the brake is ramped from the voltage it had to the
       standstill voltage; holdRamp follows the output while it is not in charge, so it
       always starts from the voltage actually applied. In E-stop the full-brake value is
       applied at once; that step is intended. *)
    holdActive := machineState = E_MachineState.Stopped AND NOT manualSelected;
    holdRamp(target := parStandstillVoltage, rate := parHoldRampRate,
             sampleTime := CONTROL_PERIOD, track := NOT holdActive, trackValue := hmiEPVoltage);
    IF machineState = E_MachineState.EStop THEN
        trackVoltage := ESTOP_VOLTAGE;
    ELSE
        trackVoltage := holdRamp.out;
    END_IF

    (* ---------------------------------------------------------------- regulator *)
    tensionPI(setpoint := hmiTensionSetpointRamp,
              actual := hmiTension,
              sampleTime := CONTROL_PERIOD,
              kp := parTensionKp,
              ki := parTensionKi,
              outMin := 0.0,
              outMax := EP_VOLTAGE_MAX,
              manual := manualSelected,
              manualTrack := parManualTrack,
              track := holdActive OR machineState = E_MachineState.EStop,
              trackValue := trackVoltage,
              decelerating := machineState = E_MachineState.Decelerating,
              decelStep := SEL(parDecelStepEnable, 0.0, parDecelStep),
              decelRate := parDecelRampRate,
              manualValue := hmiManualVoltage);
    hmiEPVoltage := tensionPI.out;

    (* A start out of standstill with the brake still near the E-stop's full pressure
       would snap the web: the PI, starting from that voltage, cannot release the brake
       faster than the E/P's 3 s lag. So a start waits until the hold ramp has arrived
       (MANUAL: the operator is responsible for the voltage). *)
    startPermitted := machineState = E_MachineState.Stopped
                      AND (manualSelected OR ABS(hmiEPVoltage - parStandstillVoltage) <= HOLD_REACHED);

    (* ---------------------------------------------------------------- output *)
    aoEP(value := hmiEPVoltage, engMin := 0.0, engMax := EP_VOLTAGE_MAX, rawMax := RAW_FULL_SCALE);
    epVoltageRaw := aoEP.raw;

    (* ---------------------------------------------------------------- alarms
       Only at steady speed in AUTO: while the speed changes the parent roll's inertia
       sets the tension (about 1490 N while accelerating at 0.5 m/s2, with the brake
       fully open), which no brake pressure can correct. The delay rides through the dip
       and overshoot after the S-curve round-out that the paper shows (about 8 s). *)
    deviationTimer(IN := regulating AND machineState = E_MachineState.Running
                         AND ABS(tensionPI.error) > parDeviationLimit,
                   PT := parDeviationDelay);
    hmiTensionDeviation := deviationTimer.Q;
END_FUNCTION_BLOCK


(* ======================================================================================
   TensionControl: the regulator on the machine's I/O (Control task, 50 ms).
   ====================================================================================== *)
PROGRAM TensionControl
VAR
    aiTensionRaw   AT %IW0   : INT;   (* load cell amplifier, 0..32767 = 0..2000 N *)
    aiSpeedRaw     AT %IW2   : INT;   (* windup surface speed, 0..32767 = 0..50 m/s *)
    aiPressureRaw  AT %IW4   : INT;   (* brake airbag pressure, 0..32767 = 0..600 kPa *)
    aiSpeedRefRaw  AT %IW6   : INT;   (* drive speed reference, 0..32767 = 0..50 m/s *)
    diEStopOk      AT %IX8.2 : BOOL;  (* E-stop circuit healthy. Normally closed, so a
                                         pressed button or a broken wire both read FALSE
                                         = emergency stop *)
    aqEPVoltage    AT %QW0   : INT;   (* E/P transducer command, 0..32767 = 0..10 V *)
    control        : FB_TensionControl;
END_VAR
    (* The E-stop is read here, not through the main task, so full brake follows within
       one Control period of the circuit opening. *)
    control(tensionRaw := aiTensionRaw, speedRaw := aiSpeedRaw, pressureRaw := aiPressureRaw,
            speedRefRaw := aiSpeedRefRaw, eStop := NOT diEStopOk OR hmiEStop,
            runCommand := gDriveRun, manualMode := gManualMode);
    aqEPVoltage := control.epVoltageRaw;
    gStartPermitted := control.startPermitted;
END_PROGRAM
