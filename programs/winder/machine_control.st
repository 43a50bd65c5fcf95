(*
    machine_control.st
    Winder: the operator's commands and the engineering screen (main task).

    MachineControl is the one place where what the HMI writes is checked: every command
    and parameter is validated here, the value in effect is written back to the HMI, and
    the validated copies go to the Control task in gSettings and gParams, each published
    in one statement. Pushbuttons are reset once seen, so a press is never lost between
    HMI polls and never acts twice.

        HMI --> MachineControl --> gSettings, gParams --> TensionControl (Control task)
                               <-- gStatus (start permitted, tripped, manual voltage)
*)

(* A REAL request checked against its range: NaN and ±INF are refused (the value in
   effect is kept and written back); a finite value outside the range is clamped when
   `clamp`, else refused. Returns TRUE when the request was refused. *)
FUNCTION F_ValidateReal : BOOL
VAR_INPUT
    minimum  : REAL;
    maximum  : REAL;
    clamp    : BOOL;              (* TRUE: clamp a finite value; FALSE: refuse it *)
END_VAR
VAR_IN_OUT
    request  : REAL;              (* the HMI's value; the value in effect on return *)
    inEffect : REAL;              (* the validated value *)
END_VAR
    (* x - x is 0.0 for every finite x, and NaN for NaN and ±INF; comparisons with NaN
       are FALSE. *)
    IF NOT (request - request = 0.0)
       OR (NOT clamp AND NOT (request >= minimum AND request <= maximum)) THEN
        F_ValidateReal := TRUE;
    ELSE
        inEffect := LIMIT(minimum, request, maximum);
        F_ValidateReal := FALSE;
    END_IF
    request := inEffect;
END_FUNCTION


PROGRAM MachineControl
VAR
    diAutoSelect    AT %IX8.0 : BOOL; (* desk selector, TRUE = AUTO allowed *)
    settings        : ST_WinderSettings;
    params          : ST_TensionParams;
    runLatch        : BOOL;           (* run requested, until stop, E-stop or a trip *)
    manualVoltage   : REAL;           (* V, the MANUAL voltage in effect *)
    manualTrackSeen : UDINT;          (* gStatus.nManualTrackCount last taken over *)
    alParameter     : FB_AlarmWord;   (* bit 0: a refused value or defaults in use *)
    firstScan       : BOOL := TRUE;
    defaultsInUse   : BOOL;           (* the parameters were lost: defaults are in use *)
END_VAR
VAR_TEMP
    refused         : BOOL;           (* a request was refused this scan *)
END_VAR
VAR CONSTANT
    PARAMETER_SIGNATURE : DWORD := 16#57494E44;   (* 'WIND' *)
END_VAR

    (* ---------------------------------------------------------------- restart
       The PERSISTENT parameters are their declared defaults after they were lost
       (a reset origin, a failed retain memory): say so until acknowledged. *)
    IF firstScan THEN
        defaultsInUse := parSignature <> PARAMETER_SIGNATURE;
        parSignature := PARAMETER_SIGNATURE;
        manualVoltage := 0.0;
        firstScan := FALSE;
    END_IF

    (* ---------------------------------------------------------------- operator
       A request is checked when it differs from the value in effect (NaN differs from
       everything), so an unchanged HMI costs one comparison per value. *)
    IF hmiTensionSetpoint <> settings.fTensionSetpoint THEN
        refused := F_ValidateReal(TENSION_SP_MIN, TENSION_SP_MAX, TRUE,
                                  hmiTensionSetpoint, settings.fTensionSetpoint) OR refused;
    END_IF
    IF hmiSpeedSetpoint <> settings.fSpeedSetpoint THEN
        refused := F_ValidateReal(0.0, SPEED_SP_MAX, TRUE, hmiSpeedSetpoint,
                                  settings.fSpeedSetpoint) OR refused;
    END_IF
    IF gStatus.nManualTrackCount <> manualTrackSeen THEN
        (* the regulator entered MANUAL from its present output *)
        manualTrackSeen := gStatus.nManualTrackCount;
        manualVoltage := gStatus.fManualVoltage;
        hmiManualVoltage := manualVoltage;
    END_IF
    IF hmiManualVoltage <> manualVoltage THEN
        refused := F_ValidateReal(0.0, EP_VOLTAGE_MAX, TRUE, hmiManualVoltage, manualVoltage)
                   OR refused;
    END_IF
    IF manualVoltage <> settings.fManualVoltage THEN
        settings.fManualVoltage := manualVoltage;
        settings.nManualCount := settings.nManualCount + 1;
    END_IF
    settings.bManual := NOT diAutoSelect OR hmiModeRequest = E_RegulatorMode.Manual;

    (* ---------------------------------------------------------------- parameters *)
    IF parTensionKp <> params.fKp THEN
        refused := F_ValidateReal(KP_MIN, KP_MAX, FALSE, parTensionKp, params.fKp) OR refused;
    END_IF
    IF parTensionKi <> params.fKi THEN
        refused := F_ValidateReal(KI_MIN, KI_MAX, FALSE, parTensionKi, params.fKi) OR refused;
    END_IF
    IF parTensionRampRate <> params.fSetpointRampRate THEN
        refused := F_ValidateReal(RAMP_RATE_MIN, 10000.0, FALSE, parTensionRampRate,
                                  params.fSetpointRampRate) OR refused;
    END_IF
    IF parStandstillVoltage <> params.fStandstillVoltage THEN
        refused := F_ValidateReal(0.5, 5.0, FALSE, parStandstillVoltage,
                                  params.fStandstillVoltage) OR refused;
    END_IF
    IF parHoldRampRate <> params.fHoldRampRate THEN
        refused := F_ValidateReal(0.1, 10.0, FALSE, parHoldRampRate, params.fHoldRampRate)
                   OR refused;
    END_IF
    IF parDeviationLimit <> params.fDeviationLimit THEN
        refused := F_ValidateReal(10.0, 1000.0, FALSE, parDeviationLimit,
                                  params.fDeviationLimit) OR refused;
    END_IF
    IF parDeviationDelay <> params.tDeviationDelay THEN
        IF parDeviationDelay >= T#1s AND parDeviationDelay <= T#10m THEN
            params.tDeviationDelay := parDeviationDelay;
        ELSE
            parDeviationDelay := params.tDeviationDelay;
            refused := TRUE;
        END_IF
    END_IF
    params.bManualTrack := parManualTrack;
    params.bFeedForward := parFeedForward;

    (* ---------------------------------------------------------------- run / stop
       A run press is accepted when the regulator permits a start; a stop, an E-stop or
       a trip drops the request. *)
    IF hmiStop OR gStatus.bEStopActive OR gStatus.bTripped THEN
        runLatch := FALSE;
    ELSIF hmiRun AND gStatus.bStartPermitted THEN
        runLatch := TRUE;
    END_IF
    settings.bRun := runLatch;
    settings.bQuickStop := hmiEStop;
    IF hmiAlarmAck THEN
        settings.nAckCount := settings.nAckCount + 1;
        defaultsInUse := FALSE;
    END_IF
    alParameter(causes := BOOL_TO_DWORD(refused OR defaultsInUse), ack := hmiAlarmAck);
    hmiParameterAlarm := alParameter.alarms.0;
    hmiRun := FALSE;
    hmiStop := FALSE;
    hmiAlarmAck := FALSE;
    hmiReadyToStart := gStatus.bStartPermitted AND NOT runLatch;

    gSettings := settings;
    gParams := params;
END_PROGRAM
