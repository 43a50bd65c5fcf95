(*
    pid.st
    FB_PID: a PID controller for a task of fixed period, in the parallel (ISA) form with
    the gain on all three terms:

        e(k) = setpoint - actual
        P(k) = Kp * e(k)
        I(k) = I(k-1) + Kp * Ts / Ti * e(k)                       (backward rectangle)
        D(k) = (Tf * D(k-1) - Kp * Td * (actual(k) - actual(k-1))) / (Tf + Ts),  Tf = Td / N
        out  = LIMIT(outMin, P + I + D, outMax)

    - The derivative acts on the measurement, not on the error, so a setpoint step gives
      no kick; its first-order filter (time constant Td / N, backward Euler) bounds its
      gain on noise at Kp * N. On a ramp of slope r it tends to -Kp * Td * r.
    - Anti-windup by conditional integration: while the output is at a limit the
      integral moves only up to the limit and then holds; it is never driven further
      into saturation, and it never moves away from it because of saturation. So the
      output leaves the limit the scan the error changes sign.
    - Modes, by priority: track (out = trackValue), manual (out = manualValue), auto.
      In track and manual the integral is set to out - P - D every scan, so the first
      auto scan starts from the last output plus one integral step (bumpless transfer);
      the derivative's filter keeps running in every mode.
    - Ti = 0 turns the integral action off (the integral then holds the value the last
      manual or track scan left: a manual reset), Td = 0 the derivative action.
    Units: actual and setpoint in the process unit (PU), the output in the output unit
    (OU), Kp in OU/PU, Ti and Td in s. Kp > 0: the output rises when actual falls below
    the setpoint (filling pump on a level); Kp < 0 the reverse.
*)
FUNCTION_BLOCK FB_PID
VAR_INPUT
    setpoint    : REAL;           (* PU *)
    actual      : REAL;           (* PU, the measurement *)
    kp          : REAL;           (* OU/PU, proportional gain *)
    ti          : REAL;           (* s, integral time; 0 = no integral action *)
    td          : REAL;           (* s, derivative time; 0 = no derivative action *)
    tdFilter    : REAL := 10.0;   (* N: the derivative's filter is Td / N (at least 1) *)
    outMin      : REAL := 0.0;    (* OU *)
    outMax      : REAL := 100.0;  (* OU *)
    manual      : BOOL;           (* TRUE: out = manualValue *)
    manualValue : REAL;           (* OU *)
    track       : BOOL;           (* TRUE: out = trackValue, over manual *)
    trackValue  : REAL;           (* OU *)
    sampleTime  : TIME := T#100ms;(* the period of the task that calls the block *)
END_VAR
VAR_OUTPUT
    out         : REAL;           (* OU, within outMin..outMax *)
    error       : REAL;           (* PU, setpoint - actual *)
    pTerm       : REAL;           (* OU *)
    iTerm       : REAL;           (* OU *)
    dTerm       : REAL;           (* OU *)
    atHigh      : BOOL;           (* out is at outMax *)
    atLow       : BOOL;           (* out is at outMin *)
END_VAR
VAR
    actualPrev  : REAL;           (* PU, the measurement of the scan before *)
    started     : BOOL;           (* FALSE until the first call *)
END_VAR
VAR_TEMP
    ts          : REAL;           (* s, the sample time *)
    tf          : REAL;           (* s, the derivative's filter time constant *)
    increment   : REAL;           (* OU, this scan's integral step *)
    unlimited   : REAL;           (* OU, P + I + D with this step, before the limits *)
END_VAR
    ts := TIME_TO_REAL(sampleTime) / 1000.0;
    error := setpoint - actual;
    pTerm := kp * error;
    IF NOT started THEN
        (* No history yet: a first derivative of zero, not of the whole measurement. *)
        actualPrev := actual;
        started := TRUE;
    END_IF
    IF td > 0.0 AND ts > 0.0 THEN
        tf := td / MAX(tdFilter, 1.0);
        dTerm := (tf * dTerm - kp * td * (actual - actualPrev)) / (tf + ts);
    ELSE
        dTerm := 0.0;
    END_IF
    actualPrev := actual;

    IF track OR manual THEN
        IF track THEN
            out := LIMIT(outMin, trackValue, outMax);
        ELSE
            out := LIMIT(outMin, manualValue, outMax);
        END_IF
        iTerm := out - pTerm - dTerm;
    ELSE
        IF ti > 0.0 THEN
            increment := kp * ts / ti * error;
            unlimited := pTerm + iTerm + increment + dTerm;
            IF increment > 0.0 AND unlimited > outMax THEN
                (* Up to the limit, and no further; never back down because of it. *)
                iTerm := MAX(iTerm, outMax - pTerm - dTerm);
            ELSIF increment < 0.0 AND unlimited < outMin THEN
                iTerm := MIN(iTerm, outMin - pTerm - dTerm);
            ELSE
                iTerm := iTerm + increment;
            END_IF
        END_IF
        out := LIMIT(outMin, pTerm + iTerm + dTerm, outMax);
    END_IF
    atHigh := out >= outMax;
    atLow := out <= outMin;
END_FUNCTION_BLOCK
