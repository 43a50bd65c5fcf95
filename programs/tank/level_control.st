(*
    level_control.st
    LevelControl: the program of the Control task (100 ms). It reads the field, supervises
    the signals, raises the alarms, holds the interlocks, starts and stops P-101 and runs
    the level controller LIC-101:

        LT-101 (%IW0) --> FB_Transmitter420 --> FB_PID --> FB_AnalogOut420 --> drive (%QW0)

    Interlocks (each stands while its alarm is latched: until its cause has gone and the
    operator has acknowledged; the pump must then be started again):
      - overflow: LAHH-101 (LT-101 above 1.80 m for 1 s) and, independent of the
        transmitter, the level switch LSHH-101 (1.85 m);
      - dry running: LSL-100, the feed sump's low level switch (2 s), and no flow at
        60 % speed or more for 10 s (FT-101);
      - the drive: its ready contact open (motor protection, drive fault), or no running
        contact 3 s after the run command.
    A faulty LT-101 (NE 43 failure current, or counts frozen for 30 s) means the safe state:
    the pump stops, the controller goes to MANUAL at 0 %, and AUTO is refused until the
    signal is good and the alarm acknowledged. The operator may run the pump in MANUAL
    meanwhile; LSHH-101 still guards the overflow.
*)
PROGRAM LevelControl
VAR
    (* the field *)
    aiLevelRaw        AT %IW0   : INT;    (* LT-101, 4..20 mA = 0..2.0 m *)
    aiFlowRaw         AT %IW2   : INT;    (* FT-101, 4..20 mA = 0..30 m3/h *)
    diHighHighOk      AT %IX4.0 : BOOL;   (* LSHH-101 closed: T-101 below 1.85 m *)
    diSumpLevelOk     AT %IX4.1 : BOOL;   (* LSL-100 closed: T-100 above 0.30 m *)
    diPumpRunning     AT %IX4.2 : BOOL;   (* the drive's running contact *)
    diPumpReady       AT %IX4.3 : BOOL;   (* the drive's ready contact; open = tripped *)
    doPumpRun         AT %QX2.0 : BOOL;   (* run command to the drive *)
    aqPumpSpeed       AT %QW0   : INT;    (* speed reference, 4..20 mA = 0..100 % *)

    (* signals *)
    levelIn           : FB_Transmitter420;
    levelStuck        : FB_StuckDetector;
    flowIn            : FB_Transmitter420;
    level             : REAL;             (* m *)
    flow              : REAL;             (* m3/h *)

    (* alarms *)
    almLevelFault     : FB_Alarm;         (* LT-101 faulty: the safe state *)
    almLevelHighHigh  : FB_Alarm;         (* LAHH-101: trip *)
    almHighHighSwitch : FB_Alarm;         (* LSHH-101: trip *)
    almLevelHigh      : FB_Alarm;         (* LAH-101: warning *)
    almLevelLow       : FB_Alarm;         (* LAL-101: warning *)
    almSumpLow        : FB_Alarm;         (* LSL-100: trip (dry running) *)
    almDryRun         : FB_Alarm;         (* no flow while pumping: trip *)
    almPumpFault      : FB_Alarm;         (* the drive: trip *)
    almFlowFault      : FB_Alarm;         (* FT-101 faulty: warning *)
    runFeedback       : TON;              (* run commanded, no running contact *)
    levelFaultEdge    : R_TRIG;
    ack               : BOOL;             (* the acknowledge pushbutton, this scan *)

    (* the pump and the controller *)
    tripActive        : BOOL;             (* an interlock holds P-101 off *)
    pumpRequest       : BOOL;             (* started by the operator, not stopped since *)
    autoMode          : BOOL;             (* AUTO in effect *)
    pid               : FB_PID;
    speedOut          : FB_AnalogOut420;
    speedReference    : REAL;             (* %, the PID's output *)
END_VAR
    (* 1. The field signals. *)
    levelIn(raw := aiLevelRaw, engMin := 0.0, engMax := LEVEL_RANGE);
    levelStuck(raw := aiLevelRaw);
    flowIn(raw := aiFlowRaw, engMin := 0.0, engMax := FLOW_RANGE);
    level := levelIn.value;
    flow := flowIn.value;
    ack := hmiAck;
    hmiAck := FALSE;

    (* 2. The alarms. The level alarms need a valid reading; the switches are wired
       closed-when-healthy, so a broken wire trips too. *)
    almLevelFault(condition := levelIn.fault OR levelStuck.stuck, ack := ack);
    almLevelHighHigh(condition := NOT levelIn.invalid AND level > LEVEL_HIGH_HIGH,
                     delay := T#1s, ack := ack);
    almHighHighSwitch(condition := NOT diHighHighOk, delay := T#500ms, ack := ack);
    almLevelHigh(condition := NOT levelIn.invalid AND level > LEVEL_HIGH, delay := T#5s,
                 ack := ack);
    almLevelLow(condition := NOT levelIn.invalid AND level < LEVEL_LOW, delay := T#5s,
                ack := ack);
    almSumpLow(condition := NOT diSumpLevelOk, delay := T#2s, ack := ack);
    almDryRun(condition := diPumpRunning AND speedReference >= DRY_RUN_MIN_SPEED
                           AND NOT flowIn.invalid AND flow < DRY_RUN_MAX_FLOW,
              delay := DRY_RUN_DELAY, ack := ack);
    runFeedback(IN := doPumpRun AND NOT diPumpRunning, PT := RUN_FEEDBACK_TIME);
    almPumpFault(condition := NOT diPumpReady OR runFeedback.Q, ack := ack);
    almFlowFault(condition := flowIn.fault, ack := ack);

    (* 3. The interlocks and the pump. *)
    tripActive := almLevelHighHigh.latched OR almHighHighSwitch.latched
                  OR almSumpLow.latched OR almDryRun.latched OR almPumpFault.latched;
    IF hmiPumpStart THEN
        IF NOT tripActive THEN
            pumpRequest := TRUE;
        END_IF
        hmiPumpStart := FALSE;
    END_IF
    IF hmiPumpStop OR tripActive THEN
        pumpRequest := FALSE;
        hmiPumpStop := FALSE;
    END_IF
    (* LT-101 has failed: the safe state. *)
    levelFaultEdge(CLK := almLevelFault.active);
    IF levelFaultEdge.Q THEN
        pumpRequest := FALSE;
        hmiModeRequest := E_Mode#Manual;
        hmiManualSpeed := 0.0;
    END_IF
    IF almLevelFault.latched THEN
        hmiModeRequest := E_Mode#Manual;
    END_IF
    doPumpRun := pumpRequest AND NOT tripActive;

    (* 4. LIC-101: tracks 0 % while the pump is off, so a start ramps up from there. *)
    autoMode := hmiModeRequest = E_Mode#Auto;
    pid(setpoint := hmiLevelSetpoint, actual := level, kp := parKp, ti := parTi,
        td := parTd, tdFilter := parTdFilter, outMin := 0.0, outMax := SPEED_RANGE,
        manual := NOT autoMode, manualValue := hmiManualSpeed,
        track := NOT doPumpRun, trackValue := 0.0, sampleTime := CONTROL_PERIOD);
    speedReference := pid.out;
    IF autoMode THEN
        hmiManualSpeed := speedReference;   (* so that MANUAL starts from here *)
    END_IF
    speedOut(value := speedReference, engMin := 0.0, engMax := SPEED_RANGE);
    aqPumpSpeed := speedOut.raw;

    (* 5. The displays and the signals for the Supervision task. *)
    hmiLevel := level;
    hmiFlow := flow;
    hmiSpeedReference := speedReference;
    IF autoMode THEN
        hmiMode := E_Mode#Auto;
    ELSE
        hmiMode := E_Mode#Manual;
    END_IF
    hmiPumpRunning := diPumpRunning;
    hmiTripActive := tripActive;
    hmiStartPermitted := NOT tripActive;
    gAlarmUnacked := almLevelFault.unacked OR almLevelHighHigh.unacked
                     OR almHighHighSwitch.unacked OR almLevelHigh.unacked
                     OR almLevelLow.unacked OR almSumpLow.unacked OR almDryRun.unacked
                     OR almPumpFault.unacked OR almFlowFault.unacked;
    gAlarmsStanding := BOOL_TO_INT(almLevelFault.latched)
                       + BOOL_TO_INT(almLevelHighHigh.latched)
                       + BOOL_TO_INT(almHighHighSwitch.latched)
                       + BOOL_TO_INT(almLevelHigh.latched) + BOOL_TO_INT(almLevelLow.latched)
                       + BOOL_TO_INT(almSumpLow.latched) + BOOL_TO_INT(almDryRun.latched)
                       + BOOL_TO_INT(almPumpFault.latched) + BOOL_TO_INT(almFlowFault.latched);
    gPumpRunning := diPumpRunning;
    gLevel := level;
END_PROGRAM
