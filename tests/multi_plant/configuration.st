CONFIGURATION Cell
    RESOURCE Cpu ON PLC
        TASK Motion (INTERVAL := T#2ms, PRIORITY := 0);
        TASK Process (INTERVAL := T#100ms, PRIORITY := 5);
        PROGRAM Motion WITH Motion : AxisControl;
        PROGRAM Process WITH Process : TankControl;
    END_RESOURCE
END_CONFIGURATION
