(* Proportional velocity control of the axis, in the 2 ms Motion task. *)
PROGRAM AxisControl
VAR
    velRaw AT %IW0 : INT;        (* -32767..32767 = -100..100 rad/s *)
    command AT %QW0 : INT;       (* -32767..32767 = -10..10 V *)
    velocity : REAL;             (* rad/s *)
    setpoint : REAL := 15.0;     (* rad/s *)
    kp : REAL := 0.6;            (* V per rad/s *)
    u : REAL;                    (* V *)
END_VAR
velocity := INT_TO_REAL(velRaw) * 100.0 / 32767.0;
u := LIMIT(-10.0, kp * (setpoint - velocity), 10.0);
command := REAL_TO_INT(u * 32767.0 / 10.0);
END_PROGRAM
