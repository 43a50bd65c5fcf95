(*
    configuration.st
    Winder rebuild: tasks and program instances.

    Interrupt (10 ms, highest priority) is the timed interrupt of the paper: the plant
    model (equations (8)-(12), integrated by RK4 with dt = Ts = 10 ms) runs there, outside
    ST. Here it only runs SimulationTick, which counts interrupts and marks every N-th one,
    the instant the discrete-time sampler passes plant values to the control software.

    Control (50 ms = N * Ts, N = 5) runs the tension regulator. It is preempted by the
    interrupt, as in the paper's figure 2.

    MainTask (20 ms, lowest priority) runs the HMI and mode logic, the paper's main
    program; both other tasks preempt it.
*)

PROGRAM SimulationTick
VAR_EXTERNAL
    gInterruptCount : UDINT;
    gSampleDue      : BOOL;
END_VAR
VAR
    phase : UINT;                 (* interrupts since the last sample, 0..N-1 *)
END_VAR
VAR CONSTANT
    N : UINT := 5;                (* interrupts per control sample: 50 ms / 10 ms *)
END_VAR
    (* A phase counter rather than gInterruptCount MOD N: the count wraps at 2^32, which
       is not a multiple of 5, and the sampling would slip by one interrupt there. *)
    gSampleDue := phase = 0;
    phase := phase + 1;
    IF phase >= N THEN
        phase := 0;
    END_IF
    gInterruptCount := gInterruptCount + 1;
END_PROGRAM

CONFIGURATION Winder
    VAR_GLOBAL
        gInterruptCount : UDINT;  (* interrupts since start; against the Control task's
                                     cycle count it shows that exactly N ran per scan *)
        gSampleDue      : BOOL;   (* TRUE in the interrupts at 0, 50, 100 ... ms, where the
                                     Control task samples: the N = 5 down-sampling flag *)
    END_VAR

    RESOURCE PLC ON CPU
        TASK Interrupt (INTERVAL := T#10ms, PRIORITY := 0);
        TASK Control (INTERVAL := T#50ms, PRIORITY := 1);
        TASK MainTask (INTERVAL := T#20ms, PRIORITY := 2);

        PROGRAM Simulation WITH Interrupt : SimulationTick;
        PROGRAM Regulator WITH Control : TensionControl;
        PROGRAM Machine WITH MainTask : MachineControl;
    END_RESOURCE
END_CONFIGURATION
