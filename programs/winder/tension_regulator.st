(*
    tension_regulator.st
    Winder: the unwind brake tension regulator and the line's sequence (Control task).

    The unwind parent roll is held back by a pneumatic brake fed by a voltage-to-pressure
    transducer (E/P); brake torque is proportional to the airbag pressure, so the
    regulator sets the web tension with the E/P voltage:

        load cell %IW0 --> FB_TensionSensor --> FB_TensionPI --+--> E/P %QW0
        encoder %IW16, speed %IW2 --> FB_DiameterCalc           |
            --> FB_RampLimits --> FB_LineRamp --> drive %QW2   |
                              \--> FB_BrakeFeedForward --------+

    FB_TensionControl is the whole regulator. It reads no globals: the program that calls
    it passes the raw inputs, the validated operator settings and parameters and the
    sample time, and it returns the raw outputs and a status for the HMI.

    Units: tension N, speed m/s, acceleration m/s², pressure kPa, E/P V, time s.
*)

{attribute 'qualified_only'}
{attribute 'strict'}
TYPE E_MachineState :
(
    Stopped := 0,       (* at standstill, brake at the standstill voltage *)
    Accelerating,       (* the line ramp speeds up *)
    Running,            (* at the speed setpoint *)
    Decelerating,       (* the line ramp slows down: stop, speed reduction, fault stop *)
    EStop               (* emergency stop, until standstill and reset *)
);
END_TYPE

{attribute 'qualified_only'}
{attribute 'strict'}
TYPE E_RegulatorMode :
(
    Manual := 0,        (* E/P voltage set by the operator *)
    Auto                (* E/P voltage set by the tension regulator *)
);
END_TYPE

(* Why the line is stopping; the more severe kind wins. *)
{attribute 'qualified_only'}
{attribute 'strict'}
TYPE E_StopKind :
(
    None := 0,          (* not stopping *)
    Normal,             (* the operator's stop: the planned ramp, tension regulated *)
    Trip,               (* a fault: a faster ramp, tension regulated or feed-forward *)
    WebBreak,           (* the web broke: full brake, the drive's quick stop *)
    EStop               (* emergency stop: full brake, the line follows the brake *)
);
END_TYPE

(* The raw signals of the field, as the I/O image holds them. *)
TYPE ST_WinderInputs :
STRUCT
    nTension        : INT;          (* load cell, counts *)
    wTensionStatus  : WORD;         (* its card's status word *)
    nSpeed          : INT;          (* windup surface speed, counts *)
    nPressure       : INT;          (* brake airbag pressure, counts (Siemens format) *)
    wPressureStatus : WORD;         (* its card's status word *)
    nSpeedRef       : INT;          (* the drive's own speed reference, counts *)
    nUnwindCount    : UINT;         (* unwind shaft encoder counter *)
    bEStopOk        : BOOL;         (* E-stop circuit healthy *)
END_STRUCT
END_TYPE

(* The operator's commands, validated by MachineControl. *)
TYPE ST_WinderSettings :
STRUCT
    fTensionSetpoint : REAL := 800.0;   (* N *)
    fSpeedSetpoint   : REAL := 25.0;    (* m/s *)
    fManualVoltage   : REAL;            (* V, the operator's E/P voltage in MANUAL *)
    nManualCount     : UDINT;           (* changes when the operator sets fManualVoltage *)
    bManual          : BOOL;            (* MANUAL requested *)
    bRun             : BOOL;            (* run requested (latched pushbutton) *)
    bQuickStop       : BOOL;            (* the HMI's E-stop button (not a safety function) *)
    nAckCount        : UDINT;           (* changes at each acknowledge press *)
END_STRUCT
END_TYPE

(* The engineering screen's parameters, validated by MachineControl. *)
TYPE ST_TensionParams :
STRUCT
    fKp                 : REAL := 0.001;  (* V/N, proportional gain *)
    fKi                 : REAL := 2.0;    (* 1/s, integral gain (reset rate) *)
    fSetpointRampRate   : REAL := 100.0;  (* N/s *)
    bManualTrack        : BOOL := TRUE;   (* MANUAL starts from the present output *)
    bFeedForward        : BOOL := TRUE;   (* brake feed-forward from the roll's inertia *)
    fStandstillVoltage  : REAL := 2.0;    (* V, brake hold at standstill *)
    fHoldRampRate       : REAL := 1.0;    (* V/s, ramp to the standstill voltage *)
    fDeviationLimit     : REAL := 150.0;  (* N, error that counts as a deviation *)
    tDeviationDelay     : TIME := T#10s;  (* a deviation lasting this long is an alarm *)
END_STRUCT
END_TYPE

(* The raw outputs to the field. *)
TYPE ST_WinderOutputs :
STRUCT
    nEPVoltage     : INT;           (* E/P command, counts *)
    nSpeedSetpoint : INT;           (* line speed reference to the windup drive, counts *)
    bDriveRun      : BOOL;          (* drive follows the speed reference *)
    bDriveEnable   : BOOL;          (* FALSE: the drive's quick stop *)
    bWindupBrakeRelease : BOOL;     (* the windup motor's holding brake released *)
END_STRUCT
END_TYPE

(* What the regulator reports to the HMI. Alarms stay until acknowledged with their
   cause gone (FB_AlarmWord); dwAlarms has one bit per alarm:
     0 load cell failed or implausible     5 slack web: tension lost, web intact
     1 windup speed signal failed          6 tension above the trip limit
     2 pressure signal or E/P failed       7 drive: the windup does not follow
     3 unwind encoder failed               8 tension off setpoint too long (no trip)
     4 web break                           9 the E-stop ramp took too long
   Bits 0, 1, 3-7 stop the line (TRIP_ALARMS). *)
TYPE ST_WinderStatus :
STRUCT
    fTension            : REAL;     (* N, the load cell's reading *)
    fPressure           : REAL;     (* kPa, measured *)
    fSpeed              : REAL;     (* m/s, measured windup speed *)
    fSpeedReference     : REAL;     (* m/s, the drive's own reference (read back) *)
    fLineReference      : REAL;     (* m/s, the line ramp's reference *)
    fEPVoltage          : REAL;     (* V, E/P command *)
    fFeedForward        : REAL;     (* V, its feed-forward part *)
    fTensionSetpointRamp : REAL;    (* N, the ramped setpoint *)
    fRadius             : REAL;     (* m, unwind roll radius *)
    fInertia            : REAL;     (* kg·m², unwind roll inertia *)
    eMachineState       : E_MachineState := E_MachineState.EStop;
    eRegulatorMode      : E_RegulatorMode;
    eStopKind           : E_StopKind;
    bEStopActive        : BOOL;     (* E-stop circuit open or HMI E-stop pressed *)
    bStartPermitted     : BOOL;     (* a run request would start the line now *)
    bTripped            : BOOL;     (* a fault stop happened; acknowledge to restart *)
    fManualVoltage      : REAL;     (* V, the MANUAL voltage in effect *)
    nManualTrackCount   : UDINT;    (* changes when the regulator set fManualVoltage *)
    dwAlarms            : DWORD;    (* the alarms, bits above *)
END_STRUCT
END_TYPE

(* The scaling of the field signals, in one place; the plant's channel tables
   (stplc.toml) model the same transmitters and cards. *)
VAR_GLOBAL CONSTANT
    TENSION_RANGE   : REAL := 2000.0; (* N at full scale of the load cell (%IW0) *)
    SPEED_RANGE     : REAL := 30.0;   (* m/s at full scale of the speed signals (%IW2,
                                         %IW6) and of the drive's reference (%QW2) *)
    PRESSURE_RANGE  : REAL := 1000.0; (* kPa at the nominal full scale of the pressure
                                         transmitter (%IW4), 0..10 bar *)
    PRESSURE_RAW_MAX : INT := 27648;  (* its card's nominal full scale (Siemens format) *)
    EP_VOLTAGE_MAX  : REAL := 10.0;   (* V at full scale of the E/P input (%QW0) *)
    RAW_FULL_SCALE  : INT := 32767;   (* counts at full scale of the other channels *)
    (* Limits of the operator's and the engineering screen's settings (MachineControl). *)
    TENSION_SP_MIN  : REAL := 100.0;  (* N, below this the load cell cannot regulate *)
    TENSION_SP_MAX  : REAL := 1500.0; (* N, the highest setpoint, below the trip limit *)
    SPEED_SP_MAX    : REAL := 25.0;   (* m/s, the winder's top speed *)
    KP_MIN          : REAL := 0.0001; (* V/N *)
    KP_MAX          : REAL := 0.01;   (* V/N, ten times the simulation's gain *)
    KI_MIN          : REAL := 0.1;    (* 1/s *)
    KI_MAX          : REAL := 10.0;   (* 1/s, Ki·Ts = 0.5 at 50 ms: beyond this the
                                         difference equation no longer approximates a PI *)
    RAMP_RATE_MIN   : REAL := 1.0;    (* N/s and V/s: a ramp must arrive *)
    TRIP_ALARMS     : DWORD := 16#00FB; (* the alarm bits that stop the line *)
END_VAR


(* ======================================================================================
   FB_TensionPI: discrete PI tension regulator with feed-forward, output limits,
   anti-windup, and AUTO / MANUAL / track / open-loop modes with bumpless transfer.

       u(k) = P(k) + I(k) + FF(k)
       P(k) = Kp * e(k)                          e = setpoint - actual   (N)
       I(k) = I(k-1) + Kp * Ki * Ts * e(k)       Kp in V/N, Ki in 1/s, Ts in s

   i.e. u = FF + Kp * (e + Ki * integral(e) dt). Anti-windup: I is clamped to the
   headroom P and FF leave inside outMin..outMax.
   Modes, by priority: track (output = trackValue), manual (output = manualValue; on
   entering it with manualTrack the manual value is set to the present output), open loop
   (the measurement is not usable: output = FF + I with I frozen, set on entering so the
   output does not move), auto. In track and manual I is set to out - P - FF, so the
   return to AUTO is bumpless.
   ====================================================================================== *)
FUNCTION_BLOCK FB_TensionPI
VAR_INPUT
    setpoint     : REAL;          (* N, tension setpoint (already ramped) *)
    actual       : REAL;          (* N, measured tension *)
    sampleTime   : TIME;          (* period of the calling task *)
    kp           : REAL := 0.001; (* V/N *)
    ki           : REAL := 2.0;   (* 1/s *)
    outMin       : REAL := 0.0;   (* V *)
    outMax       : REAL := 10.0;  (* V *)
    feedForward  : REAL;          (* V, added to the PI's output *)
    manual       : BOOL;          (* TRUE: MANUAL *)
    manualTrack  : BOOL := TRUE;  (* TRUE: on entering MANUAL, start from the output *)
    track        : BOOL;          (* TRUE: output forced to trackValue *)
    trackValue   : REAL;          (* V *)
    openLoop     : BOOL;          (* TRUE: the measurement is not usable *)
END_VAR
VAR_IN_OUT
    manualValue  : REAL;          (* V, the manual voltage; written on entering MANUAL *)
END_VAR
VAR_OUTPUT
    out          : REAL;          (* V, E/P command *)
    error        : REAL;          (* N, setpoint - actual *)
END_VAR
VAR
    integral     : REAL;          (* V, integrator state I *)
    manualLast   : BOOL;          (* MANUAL was in effect in the previous call *)
    openLoopLast : BOOL;          (* open loop was in effect in the previous call *)
END_VAR
VAR_TEMP
    ts           : REAL;          (* s *)
    pTerm        : REAL;          (* V *)
END_VAR
    ts := MAX(TIME_TO_REAL(sampleTime) / 1000.0, 0.0);
    error := setpoint - actual;
    pTerm := kp * error;

    IF track THEN
        out := LIMIT(outMin, trackValue, outMax);
    ELSIF manual THEN
        IF manualTrack AND NOT manualLast THEN
            manualValue := out;                     (* out: the previous call's output *)
        END_IF
        manualValue := LIMIT(outMin, manualValue, outMax);
        out := manualValue;
    ELSIF openLoop THEN
        IF NOT openLoopLast THEN
            integral := out - feedForward;          (* holds the last good output *)
        END_IF
        out := LIMIT(outMin, feedForward + integral, outMax);
    ELSE
        integral := integral + kp * ki * ts * error;
        integral := LIMIT(outMin - pTerm - feedForward, integral, outMax - pTerm - feedForward);
        out := LIMIT(outMin, pTerm + integral + feedForward, outMax);
    END_IF

    IF track OR manual THEN
        integral := out - pTerm - feedForward;
    END_IF
    manualLast := manual AND NOT track;
    openLoopLast := openLoop AND NOT (track OR manual);
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_TensionSensor: the load cell's plausibility. A sample is bad when the card reports
   a fault or, while supervised, when it jumps by more than jumpLimit from the last good
   sample in one call (a dead amplifier, a card clamping). value keeps the last good
   samples (filtered), so the regulator holds on the first bad one; fault is TRUE when
   samples stay bad for faultDelay, or when the good ones disagree with the tension the
   brake must be holding (model) by more than the band for plausibilityDelay (a stuck
   or drifting cell).
   ====================================================================================== *)
FUNCTION_BLOCK FB_TensionSensor
VAR_INPUT
    reading           : REAL;           (* N, this sample *)
    readingFault      : BOOL;           (* the card's or the scaling's fault *)
    supervise         : BOOL;           (* the web runs under regulation *)
    model             : REAL;           (* N, tension from brake torque and inertia *)
    modelValid        : BOOL;           (* the model's inputs are good *)
    sampleTime        : TIME;
    jumpLimit         : REAL := 600.0;  (* N per sample *)
    plausibilityBand  : REAL := 300.0;  (* N, at least *)
    plausibilityShare : REAL := 0.3;    (* of the model tension, if more *)
    filterTime        : REAL := 0.1;    (* s *)
    faultDelay        : TIME := T#200ms;
    plausibilityDelay : TIME := T#1s;
END_VAR
VAR_OUTPUT
    value             : REAL;           (* N, filtered last good samples *)
    sampleGood        : BOOL;           (* this sample is used *)
    fault             : BOOL;
    implausible       : BOOL;           (* disagrees with the model now *)
END_VAR
VAR
    lastGood          : REAL;           (* N *)
    started           : BOOL;
    filter            : FB_LowPass;
    badTimer          : TON;
    implausibleTimer  : TON;
END_VAR
    sampleGood := NOT readingFault
                  AND (NOT supervise OR NOT started OR ABS(reading - lastGood) <= jumpLimit);
    IF sampleGood THEN
        lastGood := reading;
        filter(u := reading, filterTime := filterTime, sampleTime := sampleTime,
               reset := NOT started);
        started := TRUE;
    END_IF
    value := filter.y;
    implausible := supervise AND modelValid AND sampleGood
                   AND ABS(value - model) > MAX(plausibilityBand, plausibilityShare * ABS(model));
    badTimer(IN := NOT sampleGood, PT := faultDelay);
    implausibleTimer(IN := implausible, PT := plausibilityDelay);
    fault := badTimer.Q OR implausibleTimer.Q;
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_TensionControl: the unwind tension regulator and the line sequence, from raw
   inputs to raw outputs.

   - Start: a run request starts the line from standstill when no alarm holds it, the
     E-stop is released and the measured brake pressure is at the standstill hold (in
     either mode). The line ramp is limited by the roll (FB_RampLimits).
   - Tension: PI on the load cell with the brake feed-forward; at standstill the brake
     ramps to the standstill voltage; MANUAL on request.
   - Faults stop the line (E_StopKind): a failed or implausible load cell (the brake
     continues on feed-forward from the last good output), a slack web, an over-tension,
     a windup that does not follow its reference (the ramp then follows the windup),
     a failed speed signal or encoder: a fault stop; a web break: full brake and the drive's quick stop; the E-stop: full
     brake with the line decelerating as the brake pressure allows, the drive's enable
     removed at standstill or after E_STOP_TIME_LIMIT.
   - Alarms latch until acknowledged with their cause gone; a tripped line restarts only
     after that, at standstill, with a new run request.
   ====================================================================================== *)
FUNCTION_BLOCK FB_TensionControl
VAR_INPUT
    inputs         : ST_WinderInputs;
    settings       : ST_WinderSettings;
    params         : ST_TensionParams;
    sampleTime     : TIME;              (* the calling task's period *)
    unwind         : ST_UnwindData;     (* machine data *)
    rampParams     : ST_RampParams;
END_VAR
VAR_OUTPUT
    outputs        : ST_WinderOutputs;
    status         : ST_WinderStatus;
END_VAR
VAR
    aiTension      : FB_AnalogIn;
    aiSpeed        : FB_AnalogIn;
    aiPressure     : FB_AnalogIn;
    aiSpeedRef     : FB_AnalogIn;
    aoEP           : FB_AnalogOut;
    aoSpeed        : FB_AnalogOut;
    unwindEncoder  : FB_EncoderSpeed;
    tensionSensor  : FB_TensionSensor;
    pressureModel  : FB_LowPass;        (* the pressure the E/P command should give *)
    speedModel     : FB_LowPass;        (* the windup speed the reference should give *)
    lineAccel      : FB_LowPass;        (* m/s², the measured line acceleration *)
    lineSpeedLast  : REAL;              (* m/s *)
    diameter       : FB_DiameterCalc;
    limits         : FB_RampLimits;
    lineRamp       : FB_LineRamp;
    feedForward    : FB_BrakeFeedForward;
    setpointRamp   : FB_RateLimiter;
    holdRamp       : FB_RateLimiter;
    tensionPI      : FB_TensionPI;
    pressureTimer  : TON;
    speedTimer     : TON;
    encoderTimer   : TON;
    webLossTimer   : TON;
    overTensionTimer : TON;
    deviationTimer : TON;
    eStopTimer     : TON;
    alarmWord      : FB_AlarmWord;      (* the alarms, bits as in ST_WinderStatus *)
    machineState   : E_MachineState := E_MachineState.EStop;
    stopKind       : E_StopKind := E_StopKind.EStop;  (* power-up: as after an E-stop *)
    running        : BOOL;              (* the line runs on the operator's request *)
    webTensioned   : BOOL;              (* the tension was built up since the start *)
    runArmed       : BOOL;              (* run was seen FALSE since the last stop *)
    ackLast        : UDINT;
    manualCountLast : UDINT;
    manualValue    : REAL;              (* V, the MANUAL voltage in effect *)
    initDone       : BOOL;
END_VAR
VAR_TEMP
    ack            : BOOL;              (* an acknowledge press since the last call *)
    causes         : DWORD;             (* the alarm conditions of this call *)
    pressureFailed : BOOL;              (* alarm bits in effect: raised before or now *)
    speedFailed    : BOOL;
    tensionFailed  : BOOL;
    encoderFailed  : BOOL;
    webBroken      : BOOL;
    driveFailed    : BOOL;
    eStop          : BOOL;
    tripped        : BOOL;              (* a fault alarm holds the line *)
    moving         : BOOL;              (* the line runs or coasts *)
    standstill     : BOOL;
    manualSelected : BOOL;
    sensorUsable   : BOOL;              (* the load cell's value may be regulated on *)
    regulating     : BOOL;
    openLoop       : BOOL;
    fullBrake      : BOOL;
    holdActive     : BOOL;
    lineSpeed      : REAL;              (* m/s, the windup speed used *)
    unwindSurface  : REAL;              (* m/s, unwind roll surface speed ω·R *)
    pressure       : REAL;              (* kPa, the brake pressure used *)
    speedBand      : REAL;              (* m/s *)
    speedDeviates  : BOOL;              (* the windup speed is off its reference now *)
    modelTension   : REAL;              (* N, what the brake and inertia imply *)
    target         : REAL;              (* m/s, the line ramp's target *)
    decel          : REAL;              (* m/s² *)
    jerk           : REAL;              (* m/s³ *)
    ff             : REAL;              (* V *)
    trackVoltage   : REAL;              (* V, the PI's output when forced *)
    inertia        : REAL;              (* kg·m² *)
END_VAR
VAR CONSTANT
    ZERO_SPEED        : REAL := 0.1;    (* m/s, below this the web is at standstill *)
    ON_TARGET         : REAL := 0.01;   (* m/s, the ramp this close to its target runs *)
    WEB_LOSS_TENSION  : REAL := 100.0;  (* N, the web carries no tension below this *)
    THREADING_SPEED   : REAL := 0.5;    (* m/s, below this a lost tension is no trip *)
    BRAKE_CLOSE_SPEED : REAL := 0.01;   (* m/s, the windup's holding brake closes below *)
    WEB_BREAK_SPEED   : REAL := 0.3;    (* m/s, unwind and line surface speeds apart *)
    WEB_BREAK_SHARE   : REAL := 0.03;   (* ... or this share of the line speed *)
    TENSION_TRIP      : REAL := 1800.0; (* N, over-tension trip limit *)
    PRESSURE_BAND     : REAL := 100.0;  (* kPa, measured against the E/P model *)
    HOLD_PRESSURE_BAND : REAL := 15.0;  (* kPa, the hold has arrived within this *)
    SPEED_BAND_MIN    : REAL := 0.5;    (* m/s, windup speed against its reference *)
    SPEED_BAND_SHARE  : REAL := 0.03;
    E_STOP_TIME_LIMIT : TIME := T#150s; (* the drive's quick stop after this *)
    FULL_BRAKE        : REAL := 10.0;   (* V *)
END_VAR

    (* ---------------------------------------------------------------- inputs *)
    ack := settings.nAckCount <> ackLast;
    ackLast := settings.nAckCount;
    aiTension(raw := inputs.nTension, engMin := 0.0, engMax := TENSION_RANGE,
              rawMax := RAW_FULL_SCALE, status := inputs.wTensionStatus);
    aiSpeed(raw := inputs.nSpeed, engMin := 0.0, engMax := SPEED_RANGE, rawMax := RAW_FULL_SCALE);
    aiPressure(raw := inputs.nPressure, engMin := 0.0, engMax := PRESSURE_RANGE,
               rawMax := PRESSURE_RAW_MAX, rawOverflow := 32767, faultMargin := 1000,
               status := inputs.wPressureStatus);
    aiSpeedRef(raw := inputs.nSpeedRef, engMin := 0.0, engMax := SPEED_RANGE, rawMax := RAW_FULL_SCALE);
    unwindEncoder(count := inputs.nUnwindCount, countsPerRev := unwind.fEncoderCountsPerRev,
                  sampleTime := sampleTime, filterTime := 0.2);
    IF NOT initDone THEN
        pressureModel(u := aiPressure.value, reset := TRUE, sampleTime := sampleTime);
        speedModel(u := aiSpeed.value, reset := TRUE, sampleTime := sampleTime);
        initDone := TRUE;
    END_IF
    eStop := NOT inputs.bEStopOk OR settings.bQuickStop;

    (* ---------------------------------------------------------------- brake pressure
       Against what the E/P command must give through its lag: a failed transmitter or a
       failing E/P. The model stands in for a failed measurement. *)
    pressureModel(u := status.fEPVoltage * unwind.fEPKPaPerVolt,
                  filterTime := unwind.fEPTimeConstant, sampleTime := sampleTime, reset := FALSE);
    pressureTimer(IN := aiPressure.fault
                        OR ABS(aiPressure.value - pressureModel.y) > PRESSURE_BAND,
                  PT := T#3s);
    causes.2 := pressureTimer.Q;
    pressureFailed := pressureTimer.Q OR alarmWord.alarms.2;
    pressure := SEL(aiPressure.fault, aiPressure.value, pressureModel.y);

    (* ---------------------------------------------------------------- line speed
       The windup speed against the speed its reference gives through the drive's lag.
       If it deviates and the unwind's surface speed agrees with it, the drive does not
       follow (a drive trip); if the unwind agrees with the reference, the signal failed
       and the unwind's surface speed stands in for it. *)
    speedModel(u := lineRamp.speed, filterTime := unwind.fDriveLag, sampleTime := sampleTime,
               reset := FALSE);
    unwindSurface := unwindEncoder.speed * diameter.radius;
    speedBand := MAX(SPEED_BAND_MIN, SPEED_BAND_SHARE * speedModel.y);
    speedDeviates := aiSpeed.fault OR ABS(aiSpeed.value - speedModel.y) > speedBand;
    speedTimer(IN := speedDeviates, PT := T#1s);
    causes.1 := speedTimer.Q AND ABS(unwindSurface - aiSpeed.value) > speedBand;
    speedFailed := causes.1 OR alarmWord.alarms.1;
    causes.7 := speedTimer.Q AND NOT aiSpeed.fault AND NOT speedFailed
                AND ABS(unwindSurface - aiSpeed.value) <= speedBand;
    driveFailed := causes.7 OR alarmWord.alarms.7;
    lineSpeed := SEL(speedFailed, aiSpeed.value, unwindSurface);
    lineAccel(u := (lineSpeed - lineSpeedLast) / MAX(TIME_TO_REAL(sampleTime) / 1000.0, 0.001),
              filterTime := 0.5, sampleTime := sampleTime, reset := FALSE);
    lineSpeedLast := lineSpeed;
    standstill := lineSpeed < ZERO_SPEED AND unwindSurface < ZERO_SPEED;
    (* The supervision below works on the state of the previous call; the state of this
       call is decided after the stop kind, and `moving` again with it. *)
    moving := machineState = E_MachineState.Accelerating OR machineState = E_MachineState.Running
              OR machineState = E_MachineState.Decelerating;

    (* An unwind that turns far slower than the line says the roll radius would be
       beyond a full roll: the encoder failed. *)
    encoderTimer(IN := moving AND lineSpeed > 1.0
                       AND unwindEncoder.speed * unwind.fRadiusMax < 0.8 * lineSpeed,
                 PT := T#1s);
    causes.3 := encoderTimer.Q;
    encoderFailed := causes.3 OR alarmWord.alarms.3;

    (* ---------------------------------------------------------------- load cell *)
    inertia := F_RollInertia(diameter.radius, unwind);
    modelTension := (unwind.fBrakeTorquePerKPa * pressure
                     + unwind.fBearingDamping * unwindEncoder.speed
                     + inertia / diameter.radius * lineAccel.y) / diameter.radius;
    tensionSensor(reading := aiTension.value, readingFault := aiTension.fault,
                  supervise := moving AND status.eRegulatorMode = E_RegulatorMode.Auto,
                  model := modelTension,
                  modelValid := diameter.measured AND NOT pressureFailed AND NOT speedDeviates
                                AND NOT encoderFailed AND stopKind = E_StopKind.None,
                  sampleTime := sampleTime);
    causes.0 := tensionSensor.fault;
    tensionFailed := causes.0 OR alarmWord.alarms.0;
    sensorUsable := tensionSensor.sampleGood AND NOT tensionFailed;

    (* ---------------------------------------------------------------- the web
       Tension lost while the line moves: a web break if the rolls' surface speeds part
       (nothing couples them any more), else a slack web. *)
    IF NOT moving THEN
        webTensioned := FALSE;
    ELSIF tensionSensor.value > 0.5 * settings.fTensionSetpoint THEN
        webTensioned := TRUE;             (* a start builds the tension from nothing *)
    END_IF
    webLossTimer(IN := webTensioned AND stopKind <> E_StopKind.EStop
                       AND lineRamp.speed > THREADING_SPEED AND aiTension.value < WEB_LOSS_TENSION,
                 PT := T#300ms);
    causes.4 := webLossTimer.Q AND diameter.measured AND NOT encoderFailed
                AND ABS(unwindSurface - lineSpeed) > MAX(WEB_BREAK_SPEED, WEB_BREAK_SHARE * lineSpeed);
    webBroken := causes.4 OR alarmWord.alarms.4;
    causes.5 := webLossTimer.Q AND NOT webBroken AND NOT tensionFailed;
    overTensionTimer(IN := NOT tensionFailed AND tensionSensor.value > TENSION_TRIP, PT := T#200ms);
    causes.6 := overTensionTimer.Q;
    tripped := ((alarmWord.alarms OR causes) AND TRIP_ALARMS) <> 0;

    (* ---------------------------------------------------------------- stop kind *)
    IF eStop THEN
        stopKind := E_StopKind.EStop;
    ELSIF webBroken AND stopKind <> E_StopKind.EStop THEN
        stopKind := E_StopKind.WebBreak;
    ELSIF tripped AND (stopKind = E_StopKind.None OR stopKind = E_StopKind.Normal) THEN
        stopKind := E_StopKind.Trip;
    ELSIF NOT settings.bRun AND stopKind = E_StopKind.None AND running THEN
        stopKind := E_StopKind.Normal;
    END_IF
    IF stopKind <> E_StopKind.None AND stopKind <> E_StopKind.Normal THEN
        runArmed := FALSE;
    END_IF
    IF NOT settings.bRun THEN
        runArmed := TRUE;
    END_IF
    IF stopKind <> E_StopKind.None THEN
        running := FALSE;
    END_IF
    (* A stop ends at standstill; an E-stop once released with run removed. *)
    IF standstill AND lineRamp.speed = 0.0
       AND (stopKind <> E_StopKind.EStop OR (NOT eStop AND NOT settings.bRun)) THEN
        stopKind := E_StopKind.None;
    END_IF
    eStopTimer(IN := stopKind = E_StopKind.EStop AND NOT standstill, PT := E_STOP_TIME_LIMIT);
    causes.9 := eStopTimer.Q;

    (* ---------------------------------------------------------------- start *)
    status.bStartPermitted := machineState = E_MachineState.Stopped AND stopKind = E_StopKind.None
                              AND NOT tripped AND runArmed AND NOT pressureFailed
                              AND ABS(pressure - params.fStandstillVoltage * unwind.fEPKPaPerVolt)
                                  <= HOLD_PRESSURE_BAND;
    IF NOT settings.bRun THEN
        running := FALSE;
    ELSIF status.bStartPermitted THEN
        running := TRUE;
    END_IF

    (* ---------------------------------------------------------------- line ramp *)
    limits(radius := diameter.radius, inertia := inertia, unwindSpeed := unwindEncoder.speed,
           tension := settings.fTensionSetpoint, pressure := pressure,
           data := unwind, params := rampParams);
    target := 0.0;
    decel := limits.decel;
    jerk := limits.jerk;
    IF running AND stopKind = E_StopKind.None AND settings.fSpeedSetpoint > lineRamp.speed THEN
        jerk := limits.jerkUp;
    END_IF
    CASE stopKind OF
    E_StopKind.None:
        IF running THEN
            target := settings.fSpeedSetpoint;
        END_IF
    E_StopKind.Trip:
        decel := limits.tripDecel;
    E_StopKind.WebBreak:
        decel := rampParams.fEStopDecelMax;
        jerk := rampParams.fJerkMax;
    E_StopKind.EStop:
        decel := limits.eStopDecel;
        jerk := rampParams.fJerkMax;
    END_CASE
    lineRamp(target := target, accelMax := limits.accel, decelMax := decel, jerkMax := jerk,
             sampleTime := sampleTime,
             reset := (machineState = E_MachineState.Stopped AND target = 0.0) OR driveFailed,
             resetSpeed := SEL(driveFailed, 0.0, lineSpeed));

    (* ---------------------------------------------------------------- machine state *)
    IF stopKind = E_StopKind.EStop THEN
        machineState := E_MachineState.EStop;
    ELSIF standstill AND lineRamp.speed = 0.0 THEN
        machineState := E_MachineState.Stopped;
    ELSIF stopKind <> E_StopKind.None OR target < lineRamp.speed - ON_TARGET
          OR lineRamp.speed = 0.0 THEN
        machineState := E_MachineState.Decelerating;
    ELSIF target > lineRamp.speed + ON_TARGET THEN
        machineState := E_MachineState.Accelerating;
    ELSE
        machineState := E_MachineState.Running;
    END_IF

    (* ---------------------------------------------------------------- diameter *)
    diameter(lineSpeed := lineSpeed, unwindSpeed := unwindEncoder.speed,
             measure := moving AND sensorUsable
                        AND aiTension.value > WEB_LOSS_TENSION AND NOT speedFailed
                        AND NOT encoderFailed AND stopKind = E_StopKind.None,
             restart := machineState = E_MachineState.Stopped,
             radiusMin := unwind.fCoreRadius, radiusMax := unwind.fRadiusMax,
             minSpeed := THREADING_SPEED, sampleTime := sampleTime);

    (* ---------------------------------------------------------------- mode
       Full brake stops a turning roll (also one that overruns a stopped line); at
       standstill the hold voltage holds it. *)
    fullBrake := ((stopKind = E_StopKind.EStop OR stopKind = E_StopKind.WebBreak)
                  AND NOT standstill)
                 OR (lineRamp.speed = 0.0 AND lineSpeed < ZERO_SPEED AND NOT standstill);
    (* A fault stop is the regulator's: MANUAL gives way to it. *)
    manualSelected := settings.bManual AND (stopKind = E_StopKind.None OR stopKind = E_StopKind.Normal);
    moving := machineState = E_MachineState.Accelerating OR machineState = E_MachineState.Running
              OR machineState = E_MachineState.Decelerating;
    regulating := moving AND NOT manualSelected AND NOT fullBrake AND sensorUsable;
    openLoop := moving AND NOT manualSelected AND NOT fullBrake AND NOT sensorUsable;
    holdActive := (machineState = E_MachineState.Stopped OR (standstill AND NOT fullBrake))
                  AND NOT manualSelected;

    (* ---------------------------------------------------------------- tension
       While nothing regulates, the ramped setpoint follows the measured tension, so the
       regulator takes over with no error and ramps to the operator's setpoint. *)
    setpointRamp(target := settings.fTensionSetpoint, rate := params.fSetpointRampRate,
                 sampleTime := sampleTime, track := NOT (regulating OR openLoop),
                 trackValue := tensionSensor.value);
    feedForward(tension := setpointRamp.out, radius := diameter.radius, inertia := inertia,
                unwindSpeed := unwindEncoder.speed,
                lineAccel := SEL(driveFailed, lineRamp.accel, lineAccel.y),
                measured := driveFailed,
                data := unwind, sampleTime := sampleTime);
    ff := SEL(params.bFeedForward AND moving, 0.0, feedForward.voltage);
    holdRamp(target := params.fStandstillVoltage, rate := params.fHoldRampRate,
             sampleTime := sampleTime, track := NOT holdActive, trackValue := status.fEPVoltage);
    IF settings.nManualCount <> manualCountLast THEN
        manualValue := settings.fManualVoltage;      (* the operator set a new voltage *)
    END_IF
    manualCountLast := settings.nManualCount;
    (* A confirmed load cell fault: the feed-forward alone, without the trim the PI
       learned from a signal that may have been failing for a while. *)
    IF fullBrake THEN
        trackVoltage := FULL_BRAKE;
    ELSIF holdActive THEN
        trackVoltage := holdRamp.out;
    ELSE
        trackVoltage := ff;
    END_IF
    tensionPI(setpoint := setpointRamp.out, actual := tensionSensor.value,
              sampleTime := sampleTime, kp := params.fKp, ki := params.fKi,
              outMin := 0.0, outMax := EP_VOLTAGE_MAX, feedForward := ff,
              manual := manualSelected, manualTrack := params.bManualTrack,
              track := fullBrake OR holdActive OR (openLoop AND tensionFailed),
              trackValue := trackVoltage,
              openLoop := openLoop, manualValue := manualValue);
    IF manualSelected AND manualValue <> status.fManualVoltage THEN
        status.nManualTrackCount := status.nManualTrackCount + 1;
    END_IF

    (* ---------------------------------------------------------------- outputs *)
    aoEP(value := tensionPI.out, engMin := 0.0, engMax := EP_VOLTAGE_MAX, rawMax := RAW_FULL_SCALE);
    aoSpeed(value := lineRamp.speed, engMin := 0.0, engMax := SPEED_RANGE, rawMax := RAW_FULL_SCALE);
    outputs.nEPVoltage := aoEP.raw;
    outputs.nSpeedSetpoint := aoSpeed.raw;
    outputs.bDriveRun := running OR lineRamp.speed > 0.0;
    (* The windup's holding brake closes at the end of a stop, once the windup has come
       to rest (it lags its reference at the end of the ramp, and its drive would next
       turn it backwards; a brake closed on a moving windup would jerk the stiff web),
       and opens with the next run. *)
    outputs.bWindupBrakeRelease := running OR lineRamp.speed >= THREADING_SPEED
                                   OR lineSpeed >= BRAKE_CLOSE_SPEED;
    outputs.bDriveEnable := NOT (stopKind = E_StopKind.WebBreak OR alarmWord.alarms.9
                                 OR (stopKind = E_StopKind.EStop AND standstill));

    (* ---------------------------------------------------------------- alarms *)
    deviationTimer(IN := regulating AND machineState = E_MachineState.Running
                         AND ABS(tensionPI.error) > params.fDeviationLimit,
                   PT := params.tDeviationDelay);
    causes.8 := deviationTimer.Q;
    alarmWord(causes := causes, ack := ack);

    (* ---------------------------------------------------------------- status *)
    status.fTension := aiTension.value;
    status.fPressure := aiPressure.value;
    status.fSpeed := aiSpeed.value;
    status.fSpeedReference := aiSpeedRef.value;
    status.fLineReference := lineRamp.speed;
    status.fEPVoltage := tensionPI.out;
    status.fFeedForward := ff;
    status.fTensionSetpointRamp := setpointRamp.out;
    status.fRadius := diameter.radius;
    status.fInertia := inertia;
    status.eMachineState := machineState;
    IF manualSelected THEN
        status.eRegulatorMode := E_RegulatorMode.Manual;
    ELSE
        status.eRegulatorMode := E_RegulatorMode.Auto;
    END_IF
    status.eStopKind := stopKind;
    status.bEStopActive := eStop;
    status.bTripped := tripped;
    status.fManualVoltage := manualValue;
    status.dwAlarms := alarmWord.alarms;
END_FUNCTION_BLOCK


(* ======================================================================================
   TensionControl: the regulator on the machine's I/O (Control task).
   ====================================================================================== *)
PROGRAM TensionControl
VAR
    aiTensionRaw    AT %IW0   : INT;   (* load cell, 0..32767 = 0..2000 N *)
    aiSpeedRaw      AT %IW2   : INT;   (* windup surface speed, 0..32767 = 0..30 m/s *)
    aiPressureRaw   AT %IW4   : INT;   (* brake pressure, 0..27648 = 0..1000 kPa *)
    aiSpeedRefRaw   AT %IW6   : INT;   (* the drive's speed reference, 0..30 m/s *)
    aiUnwindCount   AT %IW16  : UINT;  (* unwind encoder counter, 4096 per revolution *)
    aiTensionStatus AT %IW20  : WORD;  (* load cell card status *)
    aiPressureStatus AT %IW22 : WORD;  (* pressure card status *)
    diEStopOk       AT %IX8.2 : BOOL;  (* E-stop circuit healthy (normally closed) *)
    aqEPVoltage     AT %QW0   : INT;   (* E/P command, 0..32767 = 0..10 V *)
    aqSpeedSetpoint AT %QW2   : INT;   (* line speed reference, 0..32767 = 0..30 m/s *)
    doDriveRun      AT %QX8.0 : BOOL;  (* drive run *)
    doDriveEnable   AT %QX8.1 : BOOL;  (* drive enable; FALSE (de-energised) = quick stop *)
    doWindupBrake   AT %QX8.3 : BOOL;  (* windup holding brake; TRUE releases it *)
    inputs          : ST_WinderInputs;
    control         : FB_TensionControl;
    cycleTime       : TIME;            (* this task's period, read at the first scan *)
END_VAR
    inputs.nTension := aiTensionRaw;
    inputs.wTensionStatus := aiTensionStatus;
    inputs.nSpeed := aiSpeedRaw;
    inputs.nPressure := aiPressureRaw;
    inputs.wPressureStatus := aiPressureStatus;
    inputs.nSpeedRef := aiSpeedRefRaw;
    inputs.nUnwindCount := aiUnwindCount;
    inputs.bEStopOk := diEStopOk;
    IF cycleTime = T#0s THEN
        cycleTime := F_TaskCycleTime();
    END_IF
    control(inputs := inputs, settings := gSettings, params := gParams, sampleTime := cycleTime);
    aqEPVoltage := control.outputs.nEPVoltage;
    aqSpeedSetpoint := control.outputs.nSpeedSetpoint;
    doDriveRun := control.outputs.bDriveRun;
    doDriveEnable := control.outputs.bDriveEnable;
    doWindupBrake := control.outputs.bWindupBrakeRelease;
    gStatus := control.status;
    F_ShowStatus(gStatus);
END_PROGRAM


(* The period of the task that runs the caller, from the task's configuration. *)
FUNCTION F_TaskCycleTime : TIME
    (* CycleTime is in 100 ns units. *)
    F_TaskCycleTime := UDINT_TO_TIME(
        TwinCAT_SystemInfoVarList._TaskInfo[GETCURTASKINDEXEX()].CycleTime / 10000);
END_FUNCTION


(* The regulator's status on the HMI's display variables. *)
FUNCTION F_ShowStatus : BOOL
VAR_IN_OUT
    status : ST_WinderStatus;
END_VAR
    hmiTension := status.fTension;
    hmiPressure := status.fPressure;
    hmiSpeed := status.fSpeed;
    hmiSpeedReference := status.fSpeedReference;
    hmiLineReference := status.fLineReference;
    hmiEPVoltage := status.fEPVoltage;
    hmiTensionSetpointRamp := status.fTensionSetpointRamp;
    hmiRollRadius := status.fRadius;
    hmiMachineState := status.eMachineState;
    hmiRegulatorMode := status.eRegulatorMode;
    hmiEStopActive := status.bEStopActive;
    hmiTripped := status.bTripped;
    hmiAlarms := status.dwAlarms;
    hmiTensionSensorFault := status.dwAlarms.0;
    hmiSpeedSensorFault := status.dwAlarms.1;
    hmiPressureSensorFault := status.dwAlarms.2;
    hmiEncoderFault := status.dwAlarms.3;
    hmiWebBreak := status.dwAlarms.4;
    hmiSlackWeb := status.dwAlarms.5;
    hmiOverTension := status.dwAlarms.6;
    hmiDriveFault := status.dwAlarms.7;
    hmiTensionDeviation := status.dwAlarms.8;
    hmiEStopTimeout := status.dwAlarms.9;
    F_ShowStatus := TRUE;
END_FUNCTION
