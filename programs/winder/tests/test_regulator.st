(*
    tests/test_regulator.st
    ST unit tests of the regulator's blocks in tension_regulator.st (`stplc test
    programs/winder`): FB_RateLimiter and FB_TensionPI against their difference
    equations as the blocks' headers state them, u(k) = P(k) + I(k) + FF(k),
    P = Kp·e, I(k) = I(k-1) + Kp·Ki·Ts·e(k), with the paper's gains Kp = 0.001 V/N,
    Ki = 2 1/s and Ts = 50 ms: a 100 N error gives 0.1 V at once and 0.01 V a call.
*)

(* Rate 1 V/s at 50 ms: 0.05 V a call; the target is reached exactly, not overshot. *)
{attribute 'test'}
{attribute 'test_cycles' := '30'}
FUNCTION_BLOCK TestRateLimiterRampsAtItsRateAndStopsOnTarget
VAR
    ramp : FB_RateLimiter;
    calls : INT;
END_VAR
    calls := calls + 1;
    IF calls = 1 THEN
        ramp(target := 0.0, rate := 1.0, sampleTime := T#50ms, track := TRUE, trackValue := 0.0);
        ASSERT_NEAR(0.0, ramp.out, 0.0, 'tracking: the track value at once');
    ELSE
        ramp(target := 1.0, rate := 1.0, sampleTime := T#50ms, track := FALSE);
        IF calls <= 21 THEN
            ASSERT_NEAR(0.05 * INT_TO_REAL(calls - 1), ramp.out, 0.00001, '0.05 V a call');
        ELSE
            ASSERT_NEAR(1.0, ramp.out, 0.0, 'on target, held there');
        END_IF
    END_IF
END_FUNCTION_BLOCK


(* A negative rate holds the output, as the block says, instead of inverting LIMIT. *)
{attribute 'test'}
FUNCTION_BLOCK TestRateLimiterHoldsWithANegativeRate
VAR
    ramp : FB_RateLimiter;
END_VAR
    ramp(target := 2.0, rate := 1.0, sampleTime := T#50ms, track := TRUE, trackValue := 0.5);
    ramp(target := 2.0, rate := -3.0, sampleTime := T#50ms, track := FALSE);
    ASSERT_NEAR(0.5, ramp.out, 0.0, 'held at the last value');
END_FUNCTION_BLOCK


(* AUTO on a constant 100 N error: 0.11 V on the first call (P and one integral step),
   then 0.01 V a call: 0.2 V a second, 0.3 V after 1 s. *)
{attribute 'test'}
{attribute 'test_cycles' := '25'}
FUNCTION_BLOCK TestTensionPIProportionalAndIntegralSteps
VAR
    pi : FB_TensionPI;
    manualVoltage : REAL;
    calls : INT;
END_VAR
    calls := calls + 1;
    pi(setpoint := 900.0, actual := 800.0, sampleTime := T#50ms, kp := 0.001, ki := 2.0,
       manualValue := manualVoltage);
    ASSERT_NEAR(100.0, pi.error, 0.001, 'the error: setpoint - actual');
    ASSERT_NEAR(0.1 + 0.01 * INT_TO_REAL(calls), pi.out, 0.0001, 'P + n integral steps');
    IF calls = 20 THEN
        ASSERT_NEAR(0.3, pi.out, 0.0001, 'after 1 s: 0.1 V + 0.2 V');
    END_IF
END_FUNCTION_BLOCK


(* Anti-windup: a 20 kN error saturates at 10 V with the integral clamped to the
   headroom P leaves (I = 10 - 20 = -10 V), so a reversed error of 100 N leaves the
   limit on the very next call: P = -0.1 V, I clamped to 0 - P = 0.1 V, u = 0 V. *)
{attribute 'test'}
FUNCTION_BLOCK TestTensionPIAntiWindupLeavesTheLimitAtOnce
VAR
    pi : FB_TensionPI;
    manualVoltage : REAL;
END_VAR
    pi(setpoint := 20800.0, actual := 800.0, sampleTime := T#50ms, kp := 0.001, ki := 2.0,
       manualValue := manualVoltage);
    ASSERT_NEAR(10.0, pi.out, 0.0, 'saturated at outMax');
    pi(setpoint := 700.0, actual := 800.0, manualValue := manualVoltage);
    ASSERT_NEAR(0.0, pi.out, 0.00001, 'out of saturation at once, no wound-up integral');
END_FUNCTION_BLOCK


(* AUTO -> MANUAL -> AUTO is bumpless: MANUAL starts from the present output (manualTrack)
   and tracks the integral, so the first AUTO call differs from it by one integral step
   only (0.01 V on a 100 N error). *)
{attribute 'test'}
FUNCTION_BLOCK TestTensionPIManualTransferIsBumpless
VAR
    pi : FB_TensionPI;
    manualVoltage : REAL := 7.0;
    i : INT;
    inAuto : REAL;
END_VAR
    FOR i := 1 TO 30 DO
        pi(setpoint := 900.0, actual := 800.0, sampleTime := T#50ms, kp := 0.001, ki := 2.0,
           manual := FALSE, manualValue := manualVoltage);
    END_FOR
    inAuto := pi.out;
    ASSERT_NEAR(0.4, inAuto, 0.0001, '0.1 V + 30 integral steps');
    pi(manual := TRUE, manualValue := manualVoltage);
    ASSERT_NEAR(inAuto, pi.out, 0.0, 'entering MANUAL keeps the output');
    ASSERT_NEAR(inAuto, manualVoltage, 0.0, 'and shows it as the manual voltage');
    manualVoltage := 2.0;
    pi(manual := TRUE, manualValue := manualVoltage);
    ASSERT_NEAR(2.0, pi.out, 0.0, 'the operator sets 2 V');
    pi(manual := FALSE, manualValue := manualVoltage);
    ASSERT_NEAR(2.01, pi.out, 0.0001, 'back in AUTO: 2 V and one integral step');
END_FUNCTION_BLOCK


(* Track wins over MANUAL and AUTO, clamped to the limits; back in AUTO at zero error the
   feed-forward adds to the output at once and the integrator keeps its share (bumpless:
   it tracked out - P - FF while tracking). *)
{attribute 'test'}
FUNCTION_BLOCK TestTensionPITrackAndFeedForward
VAR
    pi : FB_TensionPI;
    manualVoltage : REAL;
END_VAR
    pi(setpoint := 800.0, actual := 800.0, sampleTime := T#50ms, kp := 0.001, ki := 2.0,
       track := TRUE, trackValue := 12.0, manual := TRUE, manualValue := manualVoltage);
    ASSERT_NEAR(10.0, pi.out, 0.0, 'track, clamped to outMax');
    pi(track := TRUE, trackValue := 3.0, manual := FALSE, feedForward := 2.5,
       manualValue := manualVoltage);
    ASSERT_NEAR(3.0, pi.out, 0.0, 'track wins over the feed-forward');
    (* the integrator holds 3.0 - 2.5 = 0.5 V; the feed-forward rises to 4 V *)
    pi(track := FALSE, feedForward := 4.0, manualValue := manualVoltage);
    ASSERT_NEAR(4.5, pi.out, 0.0001, 'AUTO: FF 4 V + the integral 0.5 V');
    pi(feedForward := 12.0, manualValue := manualVoltage);
    ASSERT_NEAR(10.0, pi.out, 0.0, 'clamped at outMax');
    (* anti-windup: I was clamped to outMax - P - FF = -2 V; at FF 4 V the output is 2 V *)
    pi(feedForward := 4.0, manualValue := manualVoltage);
    ASSERT_NEAR(2.0, pi.out, 0.0001, 'the integral was clamped to the headroom');
END_FUNCTION_BLOCK


(* Open loop holds the last output on the first call (I := out - FF), then follows the
   feed-forward with the integral frozen; an error no longer acts. *)
{attribute 'test'}
FUNCTION_BLOCK TestTensionPIOpenLoopHoldsThenFollowsTheFeedForward
VAR
    pi : FB_TensionPI;
    manualVoltage : REAL;
END_VAR
    pi(setpoint := 900.0, actual := 800.0, sampleTime := T#50ms, kp := 0.001, ki := 2.0,
       feedForward := 3.0, manualValue := manualVoltage);
    (* P 0.1 V + one integral step 0.01 V + FF 3 V *)
    ASSERT_NEAR(3.11, pi.out, 0.0001, 'AUTO');
    pi(actual := 0.0, openLoop := TRUE, manualValue := manualVoltage);
    ASSERT_NEAR(3.11, pi.out, 0.0001, 'the first bad sample: the output held');
    pi(actual := 0.0, openLoop := TRUE, feedForward := 4.0, manualValue := manualVoltage);
    ASSERT_NEAR(4.11, pi.out, 0.0001, 'then FF + the frozen integral 0.11 V');
    pi(actual := 800.0, openLoop := FALSE, feedForward := 4.0, manualValue := manualVoltage);
    (* back in AUTO: P 0.1 V + I (0.11 + 0.01) V + FF 4 V *)
    ASSERT_NEAR(4.22, pi.out, 0.0001, 'AUTO again from the frozen integral');
END_FUNCTION_BLOCK
