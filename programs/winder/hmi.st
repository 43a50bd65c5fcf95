(*
    hmi.st
    Winder: the variables the HMI maps, the commissioning parameters, and the signals
    between the tasks.

    The HMI writes the command block and the parameters. MachineControl (main task)
    validates every one of them in one place, writes back the value in effect, and
    publishes the validated copies, gSettings and gParams; the Control task uses only
    those. TensionControl (Control task) writes the display block from its status.
    All values are in engineering units.
*)

(* ---- operator commands: written by the HMI, validated by MachineControl ---- *)
VAR_GLOBAL
    hmiRun            : BOOL;     (* run pushbutton; reset by the PLC once seen *)
    hmiStop           : BOOL;     (* stop pushbutton: normal stop; reset by the PLC *)
    hmiEStop          : BOOL;     (* the HMI's stop button: the E-stop's ramp and full
                                     brake, maintained; not a safety function (that is
                                     the hardwired circuit, %IX8.2) *)
    hmiAlarmAck       : BOOL;     (* acknowledge pushbutton; reset by the PLC *)
    hmiModeRequest    : E_RegulatorMode := E_RegulatorMode.Auto; (* AUTO or MANUAL *)
    hmiManualVoltage  : REAL;     (* V, E/P voltage in MANUAL (0..10); the PLC writes
                                     back the voltage in effect *)
END_VAR
VAR_GLOBAL RETAIN
    hmiTensionSetpoint : REAL := 800.0;   (* N, web tension setpoint (100..1500) *)
    hmiSpeedSetpoint   : REAL := 25.0;    (* m/s, line speed (0..25) *)
END_VAR

(* ---- displays: written by TensionControl, read by the HMI ---- *)
VAR_GLOBAL
    hmiTension             : REAL;            (* N, measured web tension *)
    hmiPressure            : REAL;            (* kPa, measured brake airbag pressure *)
    hmiSpeed               : REAL;            (* m/s, measured windup surface speed *)
    hmiSpeedReference      : REAL;            (* m/s, the drive's speed reference *)
    hmiLineReference       : REAL;            (* m/s, the PLC's line speed ramp *)
    hmiEPVoltage           : REAL;            (* V, E/P command *)
    hmiTensionSetpointRamp : REAL;            (* N, ramped setpoint the PI regulates to *)
    hmiRollRadius          : REAL;            (* m, unwind roll radius (calculated) *)
    hmiMachineState        : E_MachineState := E_MachineState.EStop; (* present state *)
    hmiRegulatorMode       : E_RegulatorMode := E_RegulatorMode.Auto; (* mode in effect *)
    hmiEStopActive         : BOOL;            (* E-stop circuit open or HMI E-stop *)
    hmiReadyToStart        : BOOL;            (* a run press would be accepted now *)
    hmiTripped             : BOOL;            (* a fault stopped the line: acknowledge *)
    hmiAlarms              : DWORD;           (* one bit per alarm (ST_WinderStatus) *)
    hmiTensionSensorFault  : BOOL;            (* alarm: load cell failed or implausible *)
    hmiSpeedSensorFault    : BOOL;            (* alarm: windup speed signal failed *)
    hmiPressureSensorFault : BOOL;            (* alarm: pressure signal or E/P failed *)
    hmiEncoderFault        : BOOL;            (* alarm: unwind encoder failed *)
    hmiWebBreak            : BOOL;            (* alarm: web break *)
    hmiSlackWeb            : BOOL;            (* alarm: tension lost, web intact *)
    hmiOverTension         : BOOL;            (* alarm: tension above the trip limit *)
    hmiDriveFault          : BOOL;            (* alarm: windup does not follow *)
    hmiTensionDeviation    : BOOL;            (* alarm: tension off setpoint too long *)
    hmiEStopTimeout        : BOOL;            (* alarm: E-stop ramp too long *)
    hmiParameterAlarm      : BOOL;            (* alarm: an HMI value was refused, or the
                                                 parameters are at their defaults *)
END_VAR

(* ---- commissioning parameters: the engineering screen, kept over any restart ----
   The paper tuned the regulator in simulation (Kp 0.001, Ki 2) and on the machine
   (Kp 0.0045, Ki 4); see FB_TensionPI for the units. *)
VAR_GLOBAL PERSISTENT
    parTensionKp          : REAL := 0.001;  (* V/N, proportional gain (0.0001..0.01) *)
    parTensionKi          : REAL := 2.0;    (* 1/s, integral gain (0.1..10) *)
    parTensionRampRate    : REAL := 100.0;  (* N/s, setpoint ramp (1..10000) *)
    parManualTrack        : BOOL := TRUE;   (* MANUAL starts from the present output *)
    parFeedForward        : BOOL := TRUE;   (* brake feed-forward from the roll inertia *)
    parStandstillVoltage  : REAL := 2.0;    (* V, brake hold at standstill (0.5..5) *)
    parHoldRampRate       : REAL := 1.0;    (* V/s, ramp to the standstill voltage (0.1..10) *)
    parDeviationLimit     : REAL := 150.0;  (* N, deviation alarm limit (10..1000) *)
    parDeviationDelay     : TIME := T#10s;  (* deviation alarm delay (1 s..10 min) *)
    parSignature          : DWORD;          (* PARAMETER_SIGNATURE once commissioned; 0
                                               after the parameters were lost *)
END_VAR

(* ---- between the tasks: each has one writer, and each is written in one statement,
   which a higher-priority task cannot split ---- *)
VAR_GLOBAL
    gSettings : ST_WinderSettings;    (* MachineControl: validated operator commands *)
    gParams   : ST_TensionParams;     (* MachineControl: validated parameters *)
    gStatus   : ST_WinderStatus;      (* TensionControl: the regulator's status *)
END_VAR
