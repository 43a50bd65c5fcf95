(*
    hmi.st
    Winder rebuild: the variables the HMI maps, and the commissioning parameters.

    This is the PLC side of the HMI interface the paper verified first: every operator
    control writes one variable of the command block, every display reads one variable of
    the display block. All values are in engineering units (the scaling to and from
    converter counts happens in the PLC, in one place: the constants of
    tension_regulator.st), so the HMI needs no scaling of its own.

    Writers: the HMI writes the command block; MachineControl (main task) clamps the
    commands to their limits and writes them back, so the HMI always shows what is in
    effect; TensionControl (Control task) writes the display block.
*)

(* ---- operator commands: written by the HMI, clamped by MachineControl ---- *)
VAR_GLOBAL
    hmiRun            : BOOL;     (* run pushbutton: TRUE starts the drive; the PLC resets
                                     it once it has acted on it *)
    hmiStop           : BOOL;     (* stop pushbutton: normal stop; reset by the PLC *)
    hmiEStop          : BOOL;     (* emergency stop on the HMI: TRUE stops like the E-stop
                                     circuit does; maintained, the operator releases it *)
    hmiModeRequest    : E_RegulatorMode := E_RegulatorMode.Auto; (* AUTO or MANUAL *)
    hmiManualVoltage  : REAL;     (* V, E/P voltage in MANUAL (0..10); in MANUAL the PLC
                                     writes back the voltage applied *)
END_VAR
VAR_GLOBAL RETAIN
    hmiTensionSetpoint : REAL := 800.0;   (* N, web tension setpoint (0..1800) *)
    hmiSpeedSetpoint   : REAL := 25.0;    (* m/s, line speed the drive runs to (0..25) *)
END_VAR

(* ---- displays: written by the PLC, read by the HMI ---- *)
VAR_GLOBAL
    hmiTension             : REAL;            (* N, measured web tension t1 *)
    hmiPressure            : REAL;            (* kPa, measured brake airbag pressure p *)
    hmiSpeed               : REAL;            (* m/s, measured windup surface speed v2 *)
    hmiSpeedReference      : REAL;            (* m/s, the drive's speed reference v2ref *)
    hmiEPVoltage           : REAL;            (* V, E/P command sent to the D/A *)
    hmiTensionSetpointRamp : REAL;            (* N, ramped setpoint the PI regulates to *)
    hmiMachineState        : E_MachineState;  (* present machine state *)
    hmiRegulatorMode       : E_RegulatorMode; (* mode in effect (not the request) *)
    hmiEStopActive         : BOOL;            (* E-stop circuit open or HMI E-stop *)
    hmiReadyToStart        : BOOL;            (* a run press would be accepted now *)
    hmiTensionDeviation    : BOOL;            (* alarm: tension off setpoint too long *)
    hmiTensionSensorFault  : BOOL;            (* alarm: load cell signal out of range *)
    hmiSpeedSensorFault    : BOOL;            (* alarm: speed signal out of range *)
    hmiPressureSensorFault : BOOL;            (* alarm: pressure signal out of range *)
END_VAR

(* ---- commissioning parameters: the engineering screen, kept over a power cycle ----
   The paper tuned the regulator in simulation (Kp 0.001, Ki 2) and on the machine
   (Kp 0.0045, Ki 4); see FB_TensionPI for what the units mean here. *)
VAR_GLOBAL RETAIN
    parTensionKp          : REAL := 0.001;  (* V/N, proportional gain *)
    parTensionKi          : REAL := 2.0;    (* 1/s, integral gain (reset rate) *)
    parTensionRampRate    : REAL := 100.0;  (* N/s, setpoint ramp *)
    parManualTrack        : BOOL := TRUE;   (* MANUAL starts from the present output *)
    parDecelStepEnable    : BOOL := TRUE;   (* the brake step while decelerating, the
                                               paper's post-commissioning fix *)
    parDecelStep          : REAL := 5.0;    (* V, size of that step (see below) *)
    parDecelRampRate      : REAL := 10.0;   (* V/s, its ramp in and out *)
    parStandstillVoltage  : REAL := 2.0;    (* V, brake hold at standstill *)
    parHoldRampRate       : REAL := 1.0;    (* V/s, ramp to the standstill voltage *)
    parDeviationLimit     : REAL := 150.0;  (* N, tension error that counts as a deviation *)
    parDeviationDelay     : TIME := T#10s;  (* how long a deviation lasts before the alarm *)
END_VAR
