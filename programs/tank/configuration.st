(*
    configuration.st
    Tank T-101: tasks and program instances.

    ControlTask (100 ms, priority 1) runs LevelControl: signals, alarms, interlocks and
    the level controller. The plant (plant.toml) is stepped at the start of each of its
    scans, so the A/D samples the tank every 100 ms and the drive holds the reference
    between scans (the zero-order hold). T-101's time constants are minutes; the drive's
    is 0.5 s, five periods.

    SupervisionTask (500 ms, priority 2) runs Supervision: the settings' limits, the
    horn, the counters. The control task preempts it.
*)
CONFIGURATION TankPlant
    RESOURCE PLC ON CPU
        TASK ControlTask (INTERVAL := T#100ms, PRIORITY := 1);
        TASK SupervisionTask (INTERVAL := T#500ms, PRIORITY := 2);

        PROGRAM Control WITH ControlTask : LevelControl;
        PROGRAM Supervisor WITH SupervisionTask : Supervision;
    END_RESOURCE
END_CONFIGURATION
