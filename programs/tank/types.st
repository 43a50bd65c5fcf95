(*
    types.st
    Tank T-101: the types, the scaling of the field signals and the fixed limits, in one
    place. The plant's channel tables (stplc.toml) model the same cards and transmitters.

    Units: level m, flow m3/h, pump speed % of 2900 rpm, loop current mA, time s.
*)

(* The mode of the level controller LIC-101, as the operator requests it and as it is
   in effect. *)
{attribute 'qualified_only'}
{attribute 'strict'}
TYPE E_Mode :
(
    Manual := 0,        (* the pump speed is the operator's *)
    Auto                (* the PID sets the pump speed *)
);
END_TYPE

(* An alarm's state, as ISA-18.2 names them. *)
{attribute 'qualified_only'}
{attribute 'strict'}
TYPE E_AlarmState :
(
    Normal := 0,        (* condition absent, nothing to acknowledge *)
    ActiveUnacked,      (* condition present, not acknowledged yet *)
    ActiveAcked,        (* condition present, acknowledged *)
    ClearedUnacked      (* condition gone, not acknowledged yet: still on the list *)
);
END_TYPE

VAR_GLOBAL CONSTANT
    (* The analog cards: 4..20 mA reads 0..27648 counts (the nominal range); the card
       measures 0..22.8 mA linearly, so an open loop (0 mA) reads -6912 counts. *)
    RAW_AT_20MA        : INT := 27648;   (* counts at 20 mA; 4 mA reads 0 *)
    (* NAMUR NE 43: a transmitter signals a failure below 3.6 mA or above 21 mA. *)
    CURRENT_FAIL_LOW   : REAL := 3.6;    (* mA *)
    CURRENT_FAIL_HIGH  : REAL := 21.0;   (* mA *)
    LEVEL_RANGE        : REAL := 2.0;    (* m at 20 mA of LT-101 (%IW0) *)
    FLOW_RANGE         : REAL := 30.0;   (* m3/h at 20 mA of FT-101 (%IW2) *)
    SPEED_RANGE        : REAL := 100.0;  (* % at 20 mA of the speed reference (%QW0) *)
    TANK_AREA          : REAL := 0.502655;   (* m2, T-101's cross-section (0.8 m dia.) *)

    (* Alarm and trip levels of T-101 (2.0 m high, overflow nozzle at 1.95 m). *)
    LEVEL_HIGH_HIGH    : REAL := 1.80;   (* m, LAHH-101: trips the pump *)
    LEVEL_HIGH         : REAL := 1.60;   (* m, LAH-101: warning *)
    LEVEL_LOW          : REAL := 0.20;   (* m, LAL-101: warning *)
    (* Dry running: at 60 % speed and above the pump delivers at least 7.7 m3/h against
       the highest static head (T-101 full, T-100 at its low switch: 4.7 m), so less than
       1 m3/h there means it runs dry. *)
    DRY_RUN_MIN_SPEED  : REAL := 60.0;   (* % *)
    DRY_RUN_MAX_FLOW   : REAL := 1.0;    (* m3/h *)
    DRY_RUN_DELAY      : TIME := T#10s;  (* covers the drive's 5 s ramp *)
    LEVEL_STUCK_TIME   : TIME := T#30s;  (* LT-101's counts unchanged this long: stuck *)
    RUN_FEEDBACK_TIME  : TIME := T#3s;   (* run commanded, no running contact: fault *)
    SIGNAL_FAULT_DELAY : TIME := T#500ms;(* NE 43 failure current this long: fault *)

    (* The limits of the operator's settings (Supervision). *)
    SETPOINT_MIN       : REAL := 0.30;   (* m, keeps the outlet submerged *)
    SETPOINT_MAX       : REAL := 1.50;   (* m, below LAH-101 *)
    KP_MAX             : REAL := 5000.0; (* %/m *)
    TI_MAX             : REAL := 3600.0; (* s *)
    TD_MAX             : REAL := 60.0;   (* s *)

    (* The task intervals (configuration.st): the blocks that integrate or count time
       use them, so they must equal the INTERVALs. *)
    CONTROL_PERIOD     : TIME := T#100ms;
    SUPERVISION_PERIOD : TIME := T#500ms;
END_VAR

(* Signals between the Control task (LevelControl) and the Supervision task; one writer
   each. *)
VAR_GLOBAL
    gAlarmUnacked      : BOOL;           (* some alarm awaits acknowledgement (Control) *)
    gAlarmsStanding    : INT;            (* alarms on the list (Control) *)
    gPumpRunning       : BOOL;           (* the drive's running contact (Control) *)
    gLevel             : REAL;           (* m, LT-101's reading (Control) *)
END_VAR
