(*
    supervision.st
    Supervision: the program of the slower Supervision task (500 ms). The operator's
    settings within their limits, the alarm horn, the volume display and P-101's
    counters: nothing here is needed within a control period.
*)
PROGRAM Supervision
VAR
    doHorn       AT %QX2.1 : BOOL;        (* the alarm horn: sounds until acknowledged *)
    startEdge    : R_TRIG;                (* the pump's running contact closing *)
END_VAR
    (* The operator's settings, clamped and written back (the HMI shows what holds). *)
    hmiLevelSetpoint := LIMIT(SETPOINT_MIN, hmiLevelSetpoint, SETPOINT_MAX);
    hmiManualSpeed := LIMIT(0.0, hmiManualSpeed, SPEED_RANGE);
    parKp := LIMIT(0.0, parKp, KP_MAX);
    parTi := LIMIT(0.0, parTi, TI_MAX);
    parTd := LIMIT(0.0, parTd, TD_MAX);
    parTdFilter := LIMIT(1.0, parTdFilter, 20.0);

    doHorn := gAlarmUnacked;
    hmiAlarmUnacked := gAlarmUnacked;
    hmiAlarmsStanding := gAlarmsStanding;
    hmiVolume := MAX(gLevel, 0.0) * TANK_AREA;

    startEdge(CLK := gPumpRunning);
    IF startEdge.Q THEN
        pumpStarts := pumpStarts + 1;
    END_IF
    IF gPumpRunning THEN
        pumpHours := pumpHours + TIME_TO_REAL(SUPERVISION_PERIOD) / 3600000.0;
    END_IF
END_PROGRAM
