(*
    configuration.st (paper_method)
    The paper's figure 7b: the simulation in the 10 ms timed interrupt, sampled every
    N = 5 interrupts for the regulator, which runs unchanged in its 50 ms Control task;
    the HMI and mode logic in the main task, as in the machine's configuration
    (../configuration.st).
*)
CONFIGURATION WinderPaperMethod
    RESOURCE PLC ON CPU
        TASK Interrupt (INTERVAL := T#10ms, PRIORITY := 0);
        TASK Control (INTERVAL := T#50ms, PRIORITY := 1);
        TASK MainTask (INTERVAL := T#20ms, PRIORITY := 2);

        PROGRAM Simulation WITH Interrupt : PaperSimulation;
        PROGRAM Regulator WITH Control : PaperControl;
        PROGRAM Machine WITH MainTask : MachineControl;
    END_RESOURCE
END_CONFIGURATION
