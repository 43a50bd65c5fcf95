(*
    configuration.st (paper_method)
    The paper's figure 7b: the simulation and the regulator in one 10 ms timed interrupt,
    the regulator run every N = 5 interrupts; the HMI and mode logic in the main task,
    as in the machine's configuration (../configuration.st).
*)
CONFIGURATION WinderPaperMethod
    RESOURCE PLC ON CPU
        TASK Interrupt (INTERVAL := T#10ms, PRIORITY := 0);
        TASK MainTask (INTERVAL := T#20ms, PRIORITY := 2);

        PROGRAM Simulation WITH Interrupt : PaperSimulation;
        PROGRAM Machine WITH MainTask : MachineControl;
    END_RESOURCE
END_CONFIGURATION
