(* The tank's pump runs while the level is below maxLevel, in the 100 ms Process task. *)
PROGRAM TankControl
VAR
    levelRaw AT %IW2 : INT;      (* 0..32767 = 0..2 m *)
    pump AT %QX4.0 : BOOL;
    level : REAL;                (* m *)
    maxLevel : REAL := 1.8;
END_VAR
level := INT_TO_REAL(levelRaw) * 2.0 / 32767.0;
pump := level < maxLevel;
END_PROGRAM
