(*
    hmi.st
    The HMI's variables. Commands are written by the HMI (or a scenario, as an operator
    would); the PLC resets the pushbuttons once seen and writes the clamped settings back,
    so the HMI shows what is in effect. Displays are written by the PLC.
*)
VAR_GLOBAL
    (* commands *)
    hmiPumpStart      : BOOL;                     (* pushbutton: start P-101 *)
    hmiPumpStop       : BOOL;                     (* pushbutton: stop P-101 *)
    hmiAck            : BOOL;                     (* pushbutton: acknowledge the alarms *)
    hmiModeRequest    : E_Mode := E_Mode#Auto;    (* AUTO is refused while LT-101 is
                                                     faulty or its alarm unacknowledged *)
    hmiManualSpeed    : REAL;                     (* %, the speed in MANUAL; follows the
                                                     output in AUTO (bumpless) *)
    (* displays *)
    hmiLevel          : REAL;                     (* m, LT-101 *)
    hmiVolume         : REAL;                     (* m3 in T-101 *)
    hmiFlow           : REAL;                     (* m3/h, FT-101 *)
    hmiSpeedReference : REAL;                     (* %, to the drive *)
    hmiMode           : E_Mode;                   (* the mode in effect *)
    hmiPumpRunning    : BOOL;
    hmiStartPermitted : BOOL;                     (* no trip stands *)
    hmiTripActive     : BOOL;                     (* an interlock holds the pump off *)
    hmiAlarmUnacked   : BOOL;
    hmiAlarmsStanding : INT;
END_VAR

VAR_GLOBAL RETAIN
    hmiLevelSetpoint  : REAL := 1.20;             (* m, SETPOINT_MIN..SETPOINT_MAX *)
    (* the engineering screen: LIC-101's tuning. Kp 800 %/m (8 % per cm) and Ti 30 s
       are the SIMC rule for T-101 as an integrating process (README) *)
    parKp             : REAL := 800.0;            (* %/m *)
    parTi             : REAL := 30.0;             (* s; 0 = no integral action *)
    parTd             : REAL := 0.0;              (* s; a level loop needs none *)
    parTdFilter       : REAL := 10.0;             (* N of the derivative's filter *)
    (* P-101's counters *)
    pumpHours         : REAL;                     (* h run *)
    pumpStarts        : UDINT;
END_VAR
