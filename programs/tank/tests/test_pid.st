(*
    tests/test_pid.st
    ST unit tests of FB_PID (`stplc test programs/tank`), against the analytic responses
    of the difference equations in pid.st. Each call is one sample of Ts = 100 ms (the
    block's sampleTime), whatever the test's own scan period.
*)

(* P only: out = Kp * e at once, clamped to the limits. *)
{attribute 'test'}
FUNCTION_BLOCK TestPidProportionalStep
VAR
    pid : FB_PID;
END_VAR
    (* 1000 %/m on a 3 cm error: 30 % *)
    pid(setpoint := 1.20, actual := 1.17, kp := 1000.0, ti := 0.0, td := 0.0);
    ASSERT_NEAR(30.0, pid.out, 0.001, 'Kp * e');
    ASSERT_NEAR(30.0, pid.pTerm, 0.001, 'the P term');
    ASSERT_NEAR(0.0, pid.iTerm, 0.0, 'no integral action with Ti = 0');
    ASSERT_NEAR(0.0, pid.dTerm, 0.0, 'no derivative action with Td = 0');
    (* 12 cm: 120 % is clamped to outMax *)
    pid(actual := 1.08);
    ASSERT_NEAR(100.0, pid.out, 0.0, 'clamped to outMax');
    ASSERT_TRUE(pid.atHigh, 'at the high limit');
    (* the level above the setpoint: a negative P, clamped to outMin *)
    pid(actual := 1.23);
    ASSERT_NEAR(0.0, pid.out, 0.0, 'clamped to outMin');
    ASSERT_TRUE(pid.atLow, 'at the low limit');
END_FUNCTION_BLOCK


(* PI on a constant error: u(t) = Kp * e * (1 + t / Ti), so the output ramps at
   Kp * e / Ti = 2 * 1 / 10 = 0.2 per second: 0.02 per call, 4.0 after 10 s. *)
{attribute 'test'}
{attribute 'test_cycles' := '200'}
FUNCTION_BLOCK TestPidIntegralRampSlope
VAR
    pid : FB_PID;
    calls : INT;
    previous : REAL;
END_VAR
    calls := calls + 1;
    previous := pid.out;
    pid(setpoint := 1.0, actual := 0.0, kp := 2.0, ti := 10.0, td := 0.0);
    IF calls = 1 THEN
        ASSERT_NEAR(2.02, pid.out, 0.00001, 'first call: Kp * e and one integral step');
    ELSE
        ASSERT_NEAR(0.02, pid.out - previous, 0.00001, 'the slope Kp * e * Ts / Ti');
    END_IF
    IF calls = 50 THEN
        ASSERT_NEAR(3.0, pid.out, 0.0001, 'Kp * e * (1 + 5 s / 10 s)');
    END_IF
    IF calls = 100 THEN
        ASSERT_NEAR(4.0, pid.out, 0.0001, 'Kp * e * (1 + 10 s / 10 s)');
        ASSERT_NEAR(2.0, pid.iTerm, 0.0001, 'the integral after Ti: Kp * e');
        TEST_FINISHED();
    END_IF
END_FUNCTION_BLOCK


(* Anti-windup: Kp = 2, Ti = 1 s, e = 10: P = 20 and the integral grows 2 per call, so
   the output reaches outMax = 100 at call 40 (I = 80). From there the integral holds at
   80, where an unlimited integrator would reach 200 by call 100; when the error turns to
   -1 the output leaves the limit at once: P + I = -2 + 80 - 0.2 = 77.8. *)
{attribute 'test'}
{attribute 'test_cycles' := '200'}
FUNCTION_BLOCK TestPidAntiWindupHoldsIntegral
VAR
    pid : FB_PID;
    calls : INT;
END_VAR
    calls := calls + 1;
    IF calls <= 100 THEN
        pid(setpoint := 10.0, actual := 0.0, kp := 2.0, ti := 1.0, td := 0.0);
    ELSE
        pid(setpoint := 10.0, actual := 11.0);
    END_IF
    IF calls = 39 THEN
        ASSERT_NEAR(98.0, pid.out, 0.001, 'below the limit: 20 + 39 * 2');
        ASSERT_FALSE(pid.atHigh, 'not yet at the limit');
    END_IF
    IF calls = 40 OR calls = 70 OR calls = 100 THEN
        ASSERT_NEAR(100.0, pid.out, 0.0, 'at outMax');
        ASSERT_NEAR(80.0, pid.iTerm, 0.001, 'the integral holds at outMax - P');
    END_IF
    IF calls = 101 THEN
        ASSERT_NEAR(77.8, pid.out, 0.001, 'off the limit at once');
        ASSERT_FALSE(pid.atHigh, 'no longer at the limit');
        TEST_FINISHED();
    END_IF
END_FUNCTION_BLOCK


(* The same at the low limit: e = -10 gives P = -20 below outMin = 0 and the integral,
   starting at 0, holds there (it is not driven negative); e = +1 then gives
   2 + 0 + 0.2 = 2.2 at once. *)
{attribute 'test'}
{attribute 'test_cycles' := '100'}
FUNCTION_BLOCK TestPidAntiWindupLowLimit
VAR
    pid : FB_PID;
    calls : INT;
END_VAR
    calls := calls + 1;
    IF calls <= 50 THEN
        pid(setpoint := 0.0, actual := 10.0, kp := 2.0, ti := 1.0, td := 0.0);
        IF calls = 1 OR calls = 50 THEN
            ASSERT_NEAR(0.0, pid.out, 0.0, 'at outMin');
            ASSERT_NEAR(0.0, pid.iTerm, 0.0, 'the integral holds');
        END_IF
    ELSE
        pid(setpoint := 0.0, actual := -1.0);
        ASSERT_NEAR(2.2, pid.out, 0.0001, 'Kp * e plus one step, from an integral of 0');
        TEST_FINISHED();
    END_IF
END_FUNCTION_BLOCK


(* Derivative on the measurement, filtered: Kp = 2, Td = 5 s, N = 5 (Tf = 1 s), the
   measurement ramping at r = 0.1 per second (0.01 per call). The backward-Euler filter
   D(k) = (Tf * D(k-1) - Kp * Td * dx) / (Tf + Ts) gives D(k) = -Kp * Td * r * (1 - a^k)
   with a = Tf / (Tf + Ts) = 1 / 1.1: -0.614457 after 10 steps, -0.999927 after 100, and
   -Kp * Td * r = -1 in the limit. *)
{attribute 'test'}
{attribute 'test_cycles' := '200'}
FUNCTION_BLOCK TestPidDerivativeOnMeasurement
VAR
    pid : FB_PID;
    calls : INT;
END_VAR
    calls := calls + 1;
    pid(setpoint := 0.0, actual := 0.01 * INT_TO_REAL(calls - 1), kp := 2.0, ti := 0.0,
        td := 5.0, tdFilter := 5.0, outMin := -100.0, outMax := 100.0);
    IF calls = 1 THEN
        ASSERT_NEAR(0.0, pid.dTerm, 0.0, 'no derivative of the first sample');
    END_IF
    IF calls = 11 THEN
        ASSERT_NEAR(-0.614457, pid.dTerm, 0.0001, '-Kp Td r (1 - a^10)');
    END_IF
    IF calls = 101 THEN
        ASSERT_NEAR(-0.999927, pid.dTerm, 0.0001, '-Kp Td r (1 - a^100)');
        ASSERT_NEAR(-2.0 - 0.999927, pid.out, 0.0001, 'P (-Kp * 1.0) + D');
        TEST_FINISHED();
    END_IF
END_FUNCTION_BLOCK


(* The derivative ignores the setpoint: a step of the setpoint moves P by Kp times the
   step and leaves D at 0. *)
{attribute 'test'}
{attribute 'test_cycles' := '10'}
FUNCTION_BLOCK TestPidNoDerivativeKickOnSetpoint
VAR
    pid : FB_PID;
    calls : INT;
END_VAR
    calls := calls + 1;
    IF calls <= 5 THEN
        pid(setpoint := 1.0, actual := 1.0, kp := 2.0, ti := 0.0, td := 5.0,
            outMin := -100.0, outMax := 100.0);
    ELSE
        pid(setpoint := 2.0);
        ASSERT_NEAR(2.0, pid.out, 0.00001, 'P only: Kp * 1');
    END_IF
    ASSERT_NEAR(0.0, pid.dTerm, 0.0, 'no derivative kick');
END_FUNCTION_BLOCK


(* Bumpless MANUAL -> AUTO: in MANUAL at 40 % with e = 1 and Kp = 2 the integral tracks
   out - P = 38, so the first AUTO call gives 40 + one integral step
   (Kp * Ts / Ti * e = 0.02), and the output goes on from there. *)
{attribute 'test'}
{attribute 'test_cycles' := '10'}
FUNCTION_BLOCK TestPidBumplessManualToAuto
VAR
    pid : FB_PID;
    calls : INT;
END_VAR
    calls := calls + 1;
    pid(setpoint := 1.0, actual := 0.0, kp := 2.0, ti := 10.0, td := 0.0,
        manual := calls <= 5, manualValue := 40.0);
    IF calls <= 5 THEN
        ASSERT_NEAR(40.0, pid.out, 0.0, 'MANUAL: the operator$'s value');
        ASSERT_NEAR(38.0, pid.iTerm, 0.0001, 'the integral tracks out - P');
    ELSIF calls = 6 THEN
        ASSERT_NEAR(40.02, pid.out, 0.0001, 'first AUTO call: no bump');
    ELSIF calls = 7 THEN
        ASSERT_NEAR(40.04, pid.out, 0.0001, 'and on along the integral');
        TEST_FINISHED();
    END_IF
END_FUNCTION_BLOCK


(* Modes: track wins over manual; a manual value beyond the limits is clamped; with
   Ti = 0 the integral holds what MANUAL left (a manual reset), so AUTO is bumpless and
   stays there for a constant error. *)
{attribute 'test'}
{attribute 'test_cycles' := '10'}
FUNCTION_BLOCK TestPidModesAndManualReset
VAR
    pid : FB_PID;
    calls : INT;
END_VAR
    calls := calls + 1;
    IF calls = 1 THEN
        pid(setpoint := 1.0, actual := 0.5, kp := 20.0, ti := 0.0, td := 0.0,
            manual := TRUE, manualValue := 150.0, track := TRUE, trackValue := 0.0);
        ASSERT_NEAR(0.0, pid.out, 0.0, 'track over manual');
    ELSIF calls = 2 THEN
        pid(track := FALSE);
        ASSERT_NEAR(100.0, pid.out, 0.0, 'MANUAL, clamped to outMax');
    ELSIF calls = 3 THEN
        pid(manualValue := 45.0);
        ASSERT_NEAR(45.0, pid.out, 0.0, 'MANUAL at 45 %');
    ELSE
        pid(manual := FALSE);
        ASSERT_NEAR(45.0, pid.out, 0.0001, 'Ti = 0: P (10) + the held I (35)');
        ASSERT_NEAR(35.0, pid.iTerm, 0.0001, 'the manual reset');
    END_IF
END_FUNCTION_BLOCK
