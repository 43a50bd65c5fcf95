(*
    winder_model.st
    The paper's own simulation method (its figure 7b), written in the PLC: the winder
    model of equations (8)-(12) integrated by fourth-order Runge-Kutta, equations
    (3)-(7), with the windup speed reference v2ref made by an S-curve generator. Both
    blocks are meant to run in the 10 ms timed interrupt, stepped by its period dt.

    FB_WinderModel  the paper's model: E/P and airbags (8), unwind roll (9) with the
                    paper's brake (torque K_TB·p, constant R1 and J1), web span (10),
                    windup speed regulator integral (11), windup roll (12). It mirrors
                    plant/winder.py with the paper's options (brake_model = "motor",
                    build_down = false).
    FB_SCurve       the jerk- and acceleration-limited speed reference of plant/scurve.py:
                    run/target/estop commands, the estop latch, time-optimal replanning
                    at every step and exact integration of constant-jerk pieces.

    Units are SI throughout, as in plant/winder.py:
        p   Pa    brake airbag pressure          V      V    E/P input voltage
        v1  m/s   unwind surface speed           v2ref  m/s  windup speed reference
        t1  N     web tension in the span        dt     s    integration step
        n   A     windup speed regulator integral term
        v2  m/s   windup surface speed

    Precision. The winder states are REAL (32-bit), as on the paper's PLC: against the
    double-precision Python plant at the same dt the tension tracks to 0.34 N (0.05 % at
    25 m/s, far inside 1 %; tests/test_paper_method_model.py), so LREAL is not needed.
    The deviation is the rounding of the stored states: one REAL step of v1 at 25 m/s is
    EA·2e-6/v2 = 0.1 N of tension. The S-curve generator works in LREAL so that it
    reproduces plant/scurve.py step for step.
*)

TYPE ST_WinderState :
STRUCT
    p  : REAL;    (* Pa   brake airbag pressure *)
    v1 : REAL;    (* m/s  unwind surface speed *)
    t1 : REAL;    (* N    web tension *)
    n  : REAL;    (* A    windup speed regulator integral term *)
    v2 : REAL;    (* m/s  windup surface speed *)
END_STRUCT
END_TYPE

FUNCTION_BLOCK FB_WinderModel
(* The paper's winder, equations (8)-(12), advanced by one RK4 step (3)-(7) of dt per
   call, inputs V and v2ref held over the step (the D/A's zero-order hold).

   While setState is TRUE the states are loaded from pInit ... v2Init and not integrated
   (the paper entered the initial conditions into the PLC's memory before run mode); a
   call with dt <= 0 leaves the states as they are. The parameter defaults are the
   documented parameter set plant/winder_params.toml (the file DEFAULT_PARAMS_PATH of
   plant/winder.py names); tau_EP, J1, J2 and L must be positive (a zero makes the
   states infinite or NaN, as REAL division by zero does on the FPU). *)
VAR_INPUT
    V        : REAL;                (* V          E/P input voltage *)
    v2ref    : REAL;                (* m/s        windup speed reference *)
    dt       : REAL := 0.01;        (* s          integration step, the interrupt period *)
    (* Parameters, defaults from plant/winder_params.toml. *)
    tau_EP   : REAL := 3.0;         (* s          E/P + airbag time constant *)
    K_EP     : REAL := 6.0E4;       (* Pa/V       E/P gain *)
    K_TB     : REAL := 3.6E-3;      (* N·m/Pa     unwind brake torque constant *)
    R1       : REAL := 0.9;         (* m          unwind radius, operating point *)
    J1       : REAL := 2300.0;      (* kg·m²      unwind inertia, operating point *)
    B1       : REAL := 2.5;         (* N·m·s/rad  unwind viscous damping *)
    E        : REAL := 5.0E9;       (* Pa         elastic modulus of the web *)
    A        : REAL := 2.5E-4;      (* m²         cross-sectional area of the web *)
    L        : REAL := 4.0;         (* m          web span length *)
    t0       : REAL := 0.0;         (* N          tension of the web entering the span *)
    R2       : REAL := 0.5;         (* m          windup radius *)
    J2       : REAL := 1200.0;      (* kg·m²      windup inertia *)
    B2       : REAL := 2.4;         (* N·m·s/rad  windup viscous damping *)
    K_TM     : REAL := 10.0;        (* N·m/A      windup motor torque constant *)
    K_P      : REAL := 252.0;       (* A·s/m      windup speed regulator proportional gain *)
    K_I      : REAL := 12.0;        (* A/m        windup speed regulator integral gain *)
    (* Loading the states. *)
    setState : BOOL;                (* TRUE: states := the values below, no integration *)
    pInit    : REAL;                (* Pa *)
    v1Init   : REAL;                (* m/s *)
    t1Init   : REAL;                (* N *)
    nInit    : REAL;                (* A *)
    v2Init   : REAL;                (* m/s *)
END_VAR
VAR_OUTPUT
    p        : REAL;                (* Pa         brake airbag pressure *)
    v1       : REAL;                (* m/s        unwind surface speed *)
    t1       : REAL;                (* N          web tension *)
    n        : REAL;                (* A          windup speed regulator integral term *)
    v2       : REAL;                (* m/s        windup surface speed *)
END_VAR
VAR
    state    : ST_WinderState;
    dx1, dx2, dx3, dx4 : ST_WinderState;   (* the change estimates of (3)-(6) *)
    (* The parameter groups of (8)-(12), worked out once per call instead of in each of
       the four derivative evaluations of a step (the grouping of plant/winder.py's
       WinderCoefficients). *)
    kepOverTau  : REAL;             (* K_EP/tau_EP   Pa/(V·s) *)
    invTau      : REAL;             (* 1/tau_EP      1/s *)
    b1OverJ1    : REAL;             (* B1/J1         1/s *)
    r1SqOverJ1  : REAL;             (* R1²/J1        m/(N·s²) *)
    r1KtbOverJ1 : REAL;             (* R1·K_TB/J1    m/(Pa·s²) *)
    EA          : REAL;             (* E·A           N, web tensile stiffness *)
    b2OverJ2    : REAL;             (* B2/J2         1/s *)
    r2SqOverJ2  : REAL;             (* R2²/J2        m/(N·s²) *)
    r2KtmOverJ2 : REAL;             (* R2·K_TM/J2    m/(A·s²) *)
END_VAR

METHOD PRIVATE Change : ST_WinderState
(* The paper's change estimate Δx = Δt·f(x) for the state x, inputs V and v2ref held:
   f is the right-hand side of equations (8)-(12). *)
VAR_INPUT
    x : ST_WinderState;
END_VAR
VAR
    speedError   : REAL;            (* m/s  v2ref - v2 *)
    motorCommand : REAL;            (* A    K_P·(v2ref - v2) + n, the windup current *)
END_VAR
    speedError := v2ref - x.v2;
    motorCommand := K_P * speedError + x.n;
    (* (8) E/P and airbags: dp/dt = (K_EP/tau_EP)·V - p/tau_EP *)
    Change.p := dt * (kepOverTau * V - invTau * x.p);
    (* (9) unwind roll: dv1/dt = -(B1/J1)·v1 + (R1²/J1)·t1 - (R1/J1)·K_TB·p *)
    Change.v1 := dt * (-b1OverJ1 * x.v1 + r1SqOverJ1 * x.t1 - r1KtbOverJ1 * x.p);
    (* (10) web span: dt1/dt = (v2/L)·(EA - t1) - (v1/L)·(EA - t0) *)
    Change.t1 := dt * (x.v2 / L * (EA - x.t1) - x.v1 / L * (EA - t0));
    (* (11) speed regulator integral: dn/dt = K_I·(v2ref - v2) *)
    Change.n := dt * (K_I * speedError);
    (* (12) windup roll: dv2/dt = -(B2/J2)·v2 - (R2²/J2)·t1
                                  + (R2/J2)·K_TM·(K_P·(v2ref - v2) + n) *)
    Change.v2 := dt * (-b2OverJ2 * x.v2 - r2SqOverJ2 * x.t1 + r2KtmOverJ2 * motorCommand);
END_METHOD

METHOD PRIVATE TrialPoint : ST_WinderState
(* x + weight·dx: the trial state at which (4), (5) and (6) evaluate f. *)
VAR_INPUT
    x      : ST_WinderState;
    dx     : ST_WinderState;
    weight : REAL;                  (* 1/2 for the midpoint, 1 for the endpoint *)
END_VAR
    TrialPoint.p := x.p + weight * dx.p;
    TrialPoint.v1 := x.v1 + weight * dx.v1;
    TrialPoint.t1 := x.t1 + weight * dx.t1;
    TrialPoint.n := x.n + weight * dx.n;
    TrialPoint.v2 := x.v2 + weight * dx.v2;
END_METHOD

METHOD PRIVATE WeightedStep : ST_WinderState
(* Equation (7): x + (Δx1 + 2·(Δx2 + Δx3) + Δx4)/6, the state at the end of the step. *)
VAR_INPUT
    x   : ST_WinderState;
    d1  : ST_WinderState;
    d2  : ST_WinderState;
    d3  : ST_WinderState;
    d4  : ST_WinderState;
END_VAR
VAR CONSTANT
    SIXTH : REAL := 1.0 / 6.0;
END_VAR
    WeightedStep.p := x.p + (d1.p + 2.0 * (d2.p + d3.p) + d4.p) * SIXTH;
    WeightedStep.v1 := x.v1 + (d1.v1 + 2.0 * (d2.v1 + d3.v1) + d4.v1) * SIXTH;
    WeightedStep.t1 := x.t1 + (d1.t1 + 2.0 * (d2.t1 + d3.t1) + d4.t1) * SIXTH;
    WeightedStep.n := x.n + (d1.n + 2.0 * (d2.n + d3.n) + d4.n) * SIXTH;
    WeightedStep.v2 := x.v2 + (d1.v2 + 2.0 * (d2.v2 + d3.v2) + d4.v2) * SIXTH;
END_METHOD

    IF setState THEN
        state.p := pInit;
        state.v1 := v1Init;
        state.t1 := t1Init;
        state.n := nInit;
        state.v2 := v2Init;
    ELSIF dt > 0.0 THEN
        kepOverTau := K_EP / tau_EP;
        invTau := 1.0 / tau_EP;
        b1OverJ1 := B1 / J1;
        r1SqOverJ1 := R1 * R1 / J1;
        r1KtbOverJ1 := R1 / J1 * K_TB;
        EA := E * A;
        b2OverJ2 := B2 / J2;
        r2SqOverJ2 := R2 * R2 / J2;
        r2KtmOverJ2 := R2 / J2 * K_TM;
        (* Fourth-order Runge-Kutta, the paper's (3)-(7), with Δt = dt. *)
        dx1 := Change(x := state);                                                  (* (3) *)
        dx2 := Change(x := TrialPoint(x := state, dx := dx1, weight := 0.5));       (* (4) *)
        dx3 := Change(x := TrialPoint(x := state, dx := dx2, weight := 0.5));       (* (5) *)
        dx4 := Change(x := TrialPoint(x := state, dx := dx3, weight := 1.0));       (* (6) *)
        state := WeightedStep(x := state, d1 := dx1, d2 := dx2, d3 := dx3, d4 := dx4); (* (7) *)
    END_IF
    p := state.p;
    v1 := state.v1;
    t1 := state.t1;
    n := state.n;
    v2 := state.v2;
END_FUNCTION_BLOCK


TYPE ST_SCurveLimits :
STRUCT
    vMax : LREAL;   (* m/s   top speed: clamps the target (run limits only) *)
    aMax : LREAL;   (* m/s²  acceleration limit, > 0 *)
    jMax : LREAL;   (* m/s³  jerk limit, > 0 *)
END_STRUCT
END_TYPE

TYPE E_SCurveMode : (SCurveIdle, SCurveRun, SCurveStop, SCurveEStop);
END_TYPE

FUNCTION_BLOCK FB_SCurve
(* The windup speed reference v2ref: a jerk- and acceleration-limited ramp with the
   semantics of plant/scurve.py's SCurve (its docstring is the full description).

   Commands, read at every call:
     run     TRUE: ramp to target with the run limits; FALSE: normal stop to zero with
             the stop limits.
     target  speed set point (m/s), clamped to [0, runLimits.vMax].
     estop   TRUE: emergency stop to zero with the estop limits. It latches: the latch
             is released only at a call where estop is FALSE, the reference is at
             standstill (v = 0 and a = 0) and run is FALSE. So after an emergency stop
             a new run command (run seen FALSE, then TRUE) is needed to restart.
   Each call advances the reference by dt along the time-optimal constant-jerk plan from
   the present (v, a) to (goal, 0), replanned at every call and integrated exactly,
   jerk switches inside the step included. A call with dt <= 0 changes nothing.

   mode is the mode the last call ran in, except that a normal stop that has reached
   standstill reports SCurveIdle at once. The limit defaults are programs/winder's
   stplc.toml [speed_reference] with v_max = v2_max = 25 m/s. *)
VAR_INPUT
    run         : BOOL;
    target      : LREAL;            (* m/s *)
    estop       : BOOL;
    dt          : LREAL := 0.01;    (* s *)
    runLimits   : ST_SCurveLimits := (vMax := 25.0, aMax := 0.5, jMax := 0.25);
    stopLimits  : ST_SCurveLimits := (vMax := 25.0, aMax := 0.5, jMax := 0.25);
    estopLimits : ST_SCurveLimits := (vMax := 25.0, aMax := 2.0, jMax := 4.0);
END_VAR
VAR_OUTPUT
    v       : LREAL;                (* m/s   the speed reference *)
    a       : LREAL;                (* m/s²  its acceleration *)
    mode    : E_SCurveMode := SCurveIdle;
    latched : BOOL;                 (* an emergency stop is latched *)
END_VAR
VAR
    limits       : ST_SCurveLimits; (* the limits of the present mode *)
    goal         : LREAL;           (* m/s   the speed the present mode heads for *)
    aBound       : LREAL;           (* m/s²  |a| never grows above max(aMax, |a| now) *)
    (* The plan: up to three constant-jerk pieces, and the speed it ends at. *)
    pieceCount   : INT;
    pieceTime    : ARRAY[1..3] OF LREAL;    (* s *)
    pieceJerk    : ARRAY[1..3] OF LREAL;    (* m/s³ *)
    planEnd      : LREAL;           (* m/s *)
    rest         : LREAL;           (* s     what is left of the step *)
    span         : LREAL;           (* s     the part of a piece that falls in the step *)
    landed       : BOOL;            (* the plan ended within the step *)
    i            : INT;
END_VAR

METHOD PRIVATE AtStandstill : BOOL
(* v = 0 and a = 0 exactly. *)
    AtStandstill := v = 0.0 AND a = 0.0;
END_METHOD

METHOD PRIVATE UpdateMode
(* The mode of this call from the commands and the estop latch rule. *)
    IF estop THEN
        latched := TRUE;
        mode := SCurveEStop;
    ELSIF latched AND NOT (AtStandstill() AND NOT run) THEN
        mode := SCurveEStop;
    ELSE
        latched := FALSE;
        IF run THEN
            mode := SCurveRun;
        ELSIF AtStandstill() THEN
            mode := SCurveIdle;
        ELSE
            mode := SCurveStop;
        END_IF
    END_IF
END_METHOD

METHOD PRIVATE SetPiece
(* Piece number `index` of the plan: `duration` s at jerk `jerk` m/s³. *)
VAR_INPUT
    index    : INT;
    duration : LREAL;
    jerk     : LREAL;
END_VAR
    pieceTime[index] := duration;
    pieceJerk[index] := jerk;
END_METHOD

METHOD PRIVATE Plan
(* The time-optimal constant-jerk pieces from (v, a) to (toSpeed, 0) within aLimit and
   jLimit, into pieceCount/pieceTime/pieceJerk, and planEnd, the speed they end at
   (plant/scurve.py's plan). *)
VAR_INPUT
    toSpeed : LREAL;                (* m/s *)
    aLimit  : LREAL;                (* m/s² *)
    jLimit  : LREAL;                (* m/s³ *)
END_VAR
VAR
    rescueJerk : LREAL;             (* m/s³  rounds out to (0, 0) exactly *)
    brakingSpeed : LREAL;           (* m/s   v after bringing a to 0 now at jLimit *)
    gap        : LREAL;             (* m/s   toSpeed - brakingSpeed *)
    direction  : LREAL;             (* +1 accelerate, -1 decelerate *)
    a0         : LREAL;             (* m/s²  a in the direction of motion *)
    dv         : LREAL;             (* m/s   speed change in the direction of motion *)
    peakSq     : LREAL;             (* m²/s⁴ squared peak acceleration without a cruise *)
    peak       : LREAL;             (* m/s² *)
    firstJerk  : LREAL;             (* m/s³  jerk of the first piece, in the direction *)
    firstTime  : LREAL;             (* s *)
    firstGain  : LREAL;             (* m/s   speed change of the first piece *)
    cruiseTime : LREAL;             (* s *)
END_VAR
    pieceCount := 0;
    planEnd := toSpeed;
    IF a < 0.0 AND v - a * a / (2.0 * jLimit) < 0.0 THEN
        (* Decelerating too close to zero to round out at jLimit: land on (0, 0) with
           the smallest jerk that does, v >= 0 taking priority over the jerk limit. *)
        planEnd := 0.0;
        IF v > 0.0 THEN
            rescueJerk := a * a / (2.0 * v);
            SetPiece(index := 1, duration := -a / rescueJerk, jerk := rescueJerk);
            pieceCount := 1;
        END_IF
        RETURN;
    END_IF
    brakingSpeed := v + a * ABS(a) / (2.0 * jLimit);
    gap := toSpeed - brakingSpeed;
    IF ABS(gap) <= 1.0E-12 * MAX(1.0, ABS(v), ABS(toSpeed)) THEN
        (* a pure round-out *)
        IF a <> 0.0 THEN
            IF a > 0.0 THEN
                SetPiece(index := 1, duration := ABS(a) / jLimit, jerk := -jLimit);
            ELSE
                SetPiece(index := 1, duration := ABS(a) / jLimit, jerk := jLimit);
            END_IF
            pieceCount := 1;
        END_IF
        RETURN;
    END_IF
    IF gap > 0.0 THEN
        direction := 1.0;
    ELSE
        direction := -1.0;
    END_IF
    a0 := direction * a;
    dv := direction * (toSpeed - v);
    peakSq := jLimit * dv + 0.5 * a0 * a0;
    IF peakSq > 0.0 THEN
        peak := SQRT(peakSq);
    ELSE
        peak := 0.0;
    END_IF
    IF peak <= aLimit THEN
        (* no cruise: up to the peak, straight back down *)
        firstTime := MAX(0.0, (peak - a0) / jLimit);
        firstJerk := jLimit;
        cruiseTime := 0.0;
    ELSE
        IF a0 <= aLimit THEN
            firstTime := (aLimit - a0) / jLimit;
            firstJerk := jLimit;
            firstGain := (aLimit * aLimit - a0 * a0) / (2.0 * jLimit);
        ELSE
            (* above the limit (the limits changed): come down to it first *)
            firstTime := (a0 - aLimit) / jLimit;
            firstJerk := -jLimit;
            firstGain := (a0 * a0 - aLimit * aLimit) / (2.0 * jLimit);
        END_IF
        peak := aLimit;
        cruiseTime := MAX(0.0, (dv - firstGain - aLimit * aLimit / (2.0 * jLimit)) / aLimit);
    END_IF
    SetPiece(index := 1, duration := firstTime, jerk := direction * firstJerk);
    SetPiece(index := 2, duration := cruiseTime, jerk := 0.0);
    SetPiece(index := 3, duration := peak / jLimit, jerk := -direction * jLimit);
    pieceCount := 3;
END_METHOD

    IF dt > 0.0 THEN
        UpdateMode();
        CASE mode OF
            SCurveRun:
                limits := runLimits;
                goal := LIMIT(0.0, target, runLimits.vMax);
            SCurveEStop:
                limits := estopLimits;
                goal := 0.0;
        ELSE
            limits := stopLimits;
            goal := 0.0;
        END_CASE
        aBound := MAX(limits.aMax, ABS(a));
        Plan(toSpeed := goal, aLimit := limits.aMax, jLimit := limits.jMax);
        (* Follow the pieces through the step, each exactly: a linear, v quadratic. *)
        rest := dt;
        landed := TRUE;
        FOR i := 1 TO pieceCount DO
            IF pieceTime[i] > 0.0 THEN
                span := MIN(pieceTime[i], rest);
                v := v + (a * span + 0.5 * pieceJerk[i] * span * span);
                a := a + pieceJerk[i] * span;
                IF pieceTime[i] > rest THEN
                    landed := FALSE;        (* the step ends inside this piece *)
                    EXIT;
                END_IF
                rest := rest - pieceTime[i];
            END_IF
        END_FOR
        IF landed THEN
            (* the plan ends within the step: land exactly, rest for the remainder *)
            v := planEnd;
            a := 0.0;
        END_IF
        a := LIMIT(-aBound, a, aBound);
        IF v < 0.0 THEN
            v := 0.0;
        END_IF
        IF mode = SCurveStop AND AtStandstill() THEN
            mode := SCurveIdle;
        END_IF
    END_IF
END_FUNCTION_BLOCK
