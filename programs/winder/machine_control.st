(*
    machine_control.st
    Winder rebuild: the operator's commands and the regulator's mode (main task).

    As in the paper, the HMI and mode logic run in the main program, the time-critical
    regulator in its own task. MachineControl turns the HMI's pushbuttons and settings
    into the commands the drive gets (run, enable, speed setpoint) and into the
    regulator's mode; TensionControl reports back the machine state and whether a start
    is permitted.

        HMI commands --> MachineControl --> drive: run %QX8.0, enable %QX8.1, speed %QW2
                                        --> gDriveRun, gManualMode --> TensionControl
                                        (gDriveRun, gDriveEnable: the drive of the ST
                                        simulation, paper_method/)
*)
PROGRAM MachineControl
VAR
    diAutoSelect    AT %IX8.0 : BOOL; (* desk selector, TRUE = AUTO allowed *)
    diEStopOk       AT %IX8.2 : BOOL; (* E-stop circuit healthy (normally closed) *)
    doDriveRun      AT %QX8.0 : BOOL; (* drive run command: TRUE ramps to the speed
                                         setpoint, FALSE is a normal stop *)
    doDriveEnable   AT %QX8.1 : BOOL; (* drive enable: FALSE is the drive's quick stop.
                                         De-energised to stop, so a PLC in STOP (all
                                         outputs off) stops the machine *)
    aqSpeedSetpoint AT %QW2   : INT;  (* speed setpoint to the drive, 0..32767 = 0..50 m/s *)
    runLatch        : BOOL;           (* run commanded, until stop or E-stop *)
    faultManual     : BOOL;           (* MANUAL forced by a load cell fault, latched *)
    aoSpeed         : FB_AnalogOut;
    eStop           : BOOL;           (* emergency stop from either source *)
END_VAR

    (* ---------------------------------------------------------------- HMI limits
       The HMI may write anything; clamp here and write back so it shows what is in
       effect (the paper's interface test drives every control to its extremes). *)
    hmiTensionSetpoint := LIMIT(0.0, hmiTensionSetpoint, TENSION_SP_MAX);
    hmiSpeedSetpoint := LIMIT(0.0, hmiSpeedSetpoint, SPEED_SP_MAX);
    hmiManualVoltage := LIMIT(0.0, hmiManualVoltage, EP_VOLTAGE_MAX);
    (* The engineering screen's parameters, likewise. *)
    parTensionKp := LIMIT(0.0, parTensionKp, KP_MAX);
    parTensionKi := LIMIT(0.0, parTensionKi, KI_MAX);
    parTensionRampRate := MAX(parTensionRampRate, 0.0);
    parDecelStep := LIMIT(0.0, parDecelStep, DECEL_STEP_MAX);
    parDecelRampRate := MAX(parDecelRampRate, 0.0);
    parStandstillVoltage := LIMIT(0.0, parStandstillVoltage, EP_VOLTAGE_MAX);
    parHoldRampRate := MAX(parHoldRampRate, 0.0);
    parDeviationLimit := MAX(parDeviationLimit, 0.0);

    (* ---------------------------------------------------------------- run / stop
       Pushbuttons: the HMI sets them, the PLC resets them once seen, so a press is
       never lost between HMI polls and never acts twice. Stop and E-stop win over run.
       A start is accepted only when TensionControl permits it (at standstill, brake at
       its hold voltage): after an E-stop the operator must wait for the brake. *)
    eStop := NOT diEStopOk OR hmiEStop;
    IF eStop OR hmiStop THEN
        runLatch := FALSE;
    ELSIF hmiRun AND gStartPermitted THEN
        runLatch := TRUE;
    END_IF
    hmiRun := FALSE;
    hmiStop := FALSE;
    gDriveRun := runLatch;
    doDriveRun := runLatch;
    gDriveEnable := NOT eStop;
    doDriveEnable := gDriveEnable;
    hmiReadyToStart := gStartPermitted AND NOT eStop AND NOT runLatch;
    aoSpeed(value := hmiSpeedSetpoint, engMin := 0.0, engMax := SPEED_RANGE, rawMax := RAW_FULL_SCALE);
    aqSpeedSetpoint := aoSpeed.raw;

    (* ---------------------------------------------------------------- mode
       MANUAL if the desk selector or the HMI asks for it, or after a load cell fault.
       The fault latch is released only once the signal is good again and the operator
       has selected MANUAL, so AUTO is always re-entered by an operator action. *)
    IF hmiTensionSensorFault THEN
        faultManual := TRUE;
    ELSIF NOT diAutoSelect OR hmiModeRequest = E_RegulatorMode.Manual THEN
        faultManual := FALSE;
    END_IF
    gManualMode := NOT diAutoSelect OR hmiModeRequest = E_RegulatorMode.Manual OR faultManual;
END_PROGRAM
