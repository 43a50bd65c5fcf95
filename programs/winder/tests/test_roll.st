(*
    tests/test_roll.st
    ST unit tests of the roll's blocks (roll.st) and of the signal blocks they measure
    the roll with (FB_LowPass, FB_EncoderSpeed in signals.st). Every expected value is
    worked out by hand from the block's header: its difference equation, equation (9)
    J·dω/dt = R·t − B·ω − K_TB·p, or a closed form, at the machine data's defaults
    (ST_UnwindData): K_TB = 3.6 N·m/kPa, K_EP = 60 kPa/V, so 216 N·m per E/P volt and
    2160 N·m at full brake (10 V); B = 2.5 N·m·s/rad, τ_EP = 3 s, drive lag 1 s.
    The operating point used throughout: R = 0.9 m, J = 2300 kg·m² (F_RollInertia gives
    2299.75 there), ω = 27.8 rad/s, t = 800 N, so J/R = 2555.56 N·m per m/s² and the
    bearings take B·ω = 69.5 N·m.
*)

(* Ts/(T+Ts) = 0.05/(0.45+0.05) = 0.1: from 0 towards 10 the output is 10·(1 − 0.9ⁿ),
   1.0, 1.9, 2.71; reset sets it to the input; a time constant of 0 (or below) passes
   the input through. *)
{attribute 'test'}
FUNCTION_BLOCK TestLowPassBackwardEulerStepsResetAndPassThrough
VAR
    lag : FB_LowPass;
END_VAR
    lag(u := 10.0, filterTime := 0.45, sampleTime := T#50ms);
    ASSERT_NEAR(1.0, lag.y, 0.00001, 'first step: 0.1 of the way');
    lag(u := 10.0);
    ASSERT_NEAR(1.9, lag.y, 0.00001, 'second step: 10·(1 − 0.9²)');
    lag(u := 10.0);
    ASSERT_NEAR(2.71, lag.y, 0.00001, 'third step: 10·(1 − 0.9³)');
    lag(u := 0.0);
    ASSERT_NEAR(2.439, lag.y, 0.00001, 'towards 0: 2.71·0.9');
    lag(u := 5.0, reset := TRUE);
    ASSERT_NEAR(5.0, lag.y, 0.0, 'reset: the input at once');
    lag(u := 6.0, reset := FALSE);
    ASSERT_NEAR(5.1, lag.y, 0.00001, 'filtering again from the reset value');
    lag(u := 7.0, filterTime := 0.0);
    ASSERT_NEAR(7.0, lag.y, 0.0, 'filterTime 0 passes the input through');
    lag(u := -3.0, filterTime := -1.0);
    ASSERT_NEAR(-3.0, lag.y, 0.0, 'a negative filterTime passes it through too');
END_FUNCTION_BLOCK


(* 4096 counts a revolution, 50 ms a call, no filter: n counts a call is
   n / 4096 · 2π / 0.05 rad/s, so 100 counts are 3.06796 rad/s. The first call has no
   previous count and gives 0. 65500 → 40 wraps the 16-bit counter: 40 + 65536 − 65500
   = +76 counts, 2.33165 rad/s; 30 → 65506 counts down through 0: −60 counts,
   −1.84078 rad/s. With a 0.45 s filter, Ts/(T+Ts) = 0.1, so a constant 100 counts a
   call gives 0.1, then 0.19 of 3.06796 rad/s (the filter starts at 0, the first
   speed). *)
{attribute 'test'}
FUNCTION_BLOCK TestEncoderSpeedFromCountsWrapsBothWays
VAR
    encoder : FB_EncoderSpeed;
    filtered : FB_EncoderSpeed;
END_VAR
    encoder(count := 1000, countsPerRev := 4096.0, sampleTime := T#50ms, filterTime := 0.0);
    ASSERT_NEAR(0.0, encoder.speed, 0.0, 'the first call: no difference yet');
    encoder(count := 1100);
    ASSERT_NEAR(3.067962, encoder.speed, 0.00001, '100 counts in 50 ms');
    encoder(count := 1200);
    ASSERT_NEAR(3.067962, encoder.speed, 0.00001, 'the same speed again');
    encoder(count := 1200);
    ASSERT_NEAR(0.0, encoder.speed, 0.0, 'standing still');
    encoder(count := 65500);
    encoder(count := 40);
    ASSERT_NEAR(2.331651, encoder.speed, 0.00001, 'a wrap up: +76 counts');
    encoder(count := 30);
    encoder(count := 65506);
    ASSERT_NEAR(-1.840777, encoder.speed, 0.00001, 'counting down through 0: -60 counts');
    filtered(count := 0, countsPerRev := 4096.0, sampleTime := T#50ms, filterTime := 0.45);
    filtered(count := 100);
    ASSERT_NEAR(0.3067962, filtered.speed, 0.000005, 'filtered: 0.1 of the raw speed');
    filtered(count := 200);
    ASSERT_NEAR(0.5829127, filtered.speed, 0.000005, 'filtered: 0.19 of the raw speed');
END_FUNCTION_BLOCK


(* J = J_core + π/2·ρ·w·(R⁴ − Rc⁴), π/2·800·2.5 = 3141.59 kg/m:
   R = 0.9 m: 264 + 3141.59·(0.6561 − 0.0081) = 2299.75 kg·m²;
   R = 1.2 m: 264 + 3141.59·(2.0736 − 0.0081) = 6752.96 kg·m²;
   at the core radius the spool alone, 264 kg·m², and no less inside it. *)
{attribute 'test'}
FUNCTION_BLOCK TestRollInertiaOfSpoolAndPaper
VAR
    data : ST_UnwindData;
END_VAR
    ASSERT_NEAR(2299.752, F_RollInertia(radius := 0.9, data := data), 0.01, 'R = 0.9 m');
    ASSERT_NEAR(6752.960, F_RollInertia(radius := 1.2, data := data), 0.02, 'a full roll');
    ASSERT_NEAR(264.0, F_RollInertia(radius := 0.3, data := data), 0.001, 'the bare spool');
    ASSERT_NEAR(264.0, F_RollInertia(radius := 0.2, data := data), 0.0, 'never below the spool');
    data.fWebWidth := 1.25;
    (* half the width, half the paper: 264 + 1017.88 *)
    ASSERT_NEAR(1281.876, F_RollInertia(radius := 0.9, data := data), 0.01, 'half the width');
END_FUNCTION_BLOCK


(* restart: the full roll's radius, not measured. Measuring v = 22.5 m/s at ω = 25 rad/s
   (v/ω = 0.9 m) with the 2 s filter at 50 ms, Ts/(T+Ts) = 1/41: R(n) = 0.9 + 0.3·(40/41)ⁿ,
   1.192683 after one call, 1.185544 after two, 1.009004 after 41 (about one time
   constant), 0.9 after 900 (45 s). *)
{attribute 'test'}
FUNCTION_BLOCK TestDiameterCalcConvergesByTheFilterLaw
VAR
    diameter : FB_DiameterCalc;
    i : INT;
END_VAR
    diameter(lineSpeed := 0.0, unwindSpeed := 0.0, measure := FALSE, restart := TRUE,
             radiusMin := 0.3, radiusMax := 1.2, sampleTime := T#50ms);
    ASSERT_NEAR(1.2, diameter.radius, 0.0, 'restart: the full roll');
    ASSERT_FALSE(diameter.measured, 'restart: not measured');
    diameter(lineSpeed := 22.5, unwindSpeed := 25.0, measure := TRUE, restart := FALSE);
    ASSERT_NEAR(1.192683, diameter.radius, 0.00001, 'one filter step towards 0.9 m');
    ASSERT_TRUE(diameter.measured, 'measured');
    diameter(lineSpeed := 22.5, unwindSpeed := 25.0);
    ASSERT_NEAR(1.185544, diameter.radius, 0.00001, 'two steps');
    FOR i := 3 TO 41 DO
        diameter(lineSpeed := 22.5, unwindSpeed := 25.0);
    END_FOR
    ASSERT_NEAR(1.009004, diameter.radius, 0.0001, '41 steps: 0.9 + 0.3·(40/41)^41');
    FOR i := 42 TO 900 DO
        diameter(lineSpeed := 22.5, unwindSpeed := 25.0);
    END_FOR
    ASSERT_NEAR(0.9, diameter.radius, 0.0001, 'settled on v/ω');
    diameter(restart := TRUE);
    ASSERT_NEAR(1.2, diameter.radius, 0.0, 'a new roll: the full roll again');
    ASSERT_FALSE(diameter.measured, 'and not measured');
END_FUNCTION_BLOCK


(* No update while measure is FALSE, at a line speed not above minSpeed (1 m/s), or
   with the unwind so slow that even a full roll's surface (ω·1.2 m) is not above it.
   With no filter the radius is v/ω clamped: 10 m/s at 20 rad/s is 0.5 m, 5 m/s at
   1 rad/s (5 m) gives the full roll, 3 m/s at 20 rad/s (0.15 m) the spool. *)
{attribute 'test'}
FUNCTION_BLOCK TestDiameterCalcHoldsWithoutAGoodMeasurementAndClamps
VAR
    diameter : FB_DiameterCalc;
    unfiltered : FB_DiameterCalc;
END_VAR
    diameter(restart := TRUE, radiusMin := 0.3, radiusMax := 1.2, sampleTime := T#50ms);
    diameter(lineSpeed := 22.5, unwindSpeed := 25.0, measure := FALSE, restart := FALSE);
    ASSERT_NEAR(1.2, diameter.radius, 0.0, 'measure FALSE: held');
    ASSERT_FALSE(diameter.measured, 'measure FALSE: not measured');
    diameter(lineSpeed := 1.0, unwindSpeed := 2.0, measure := TRUE);
    ASSERT_NEAR(1.2, diameter.radius, 0.0, 'v = minSpeed: too slow, held');
    diameter(lineSpeed := 22.5, unwindSpeed := 0.8, measure := TRUE);
    ASSERT_NEAR(1.2, diameter.radius, 0.0, 'ω·Rmax = 0.96 m/s: too slow, held');
    ASSERT_FALSE(diameter.measured, 'still not measured');
    diameter(lineSpeed := 22.5, unwindSpeed := 25.0, measure := TRUE);
    ASSERT_NEAR(1.192683, diameter.radius, 0.00001, 'a good measurement moves it');
    diameter(lineSpeed := 22.5, unwindSpeed := 12.5, measure := FALSE);
    ASSERT_NEAR(1.192683, diameter.radius, 0.0, 'measure FALSE again: held');
    ASSERT_TRUE(diameter.measured, 'measured stays until a restart');
    unfiltered(restart := TRUE, radiusMin := 0.3, radiusMax := 1.2, filterTime := 0.0,
               sampleTime := T#50ms);
    unfiltered(lineSpeed := 10.0, unwindSpeed := 20.0, measure := TRUE, restart := FALSE);
    ASSERT_NEAR(0.5, unfiltered.radius, 0.000001, 'v/ω unfiltered');
    unfiltered(lineSpeed := 5.0, unwindSpeed := 1.0);
    ASSERT_NEAR(1.2, unfiltered.radius, 0.0, '5 m: clamped to radiusMax');
    unfiltered(lineSpeed := 3.0, unwindSpeed := 20.0);
    ASSERT_NEAR(0.3, unfiltered.radius, 0.0, '0.15 m: clamped to radiusMin');
END_FUNCTION_BLOCK


(* The header: "until it is measured, every limit is the full roll's". Before the first
   restart (FB_TensionControl powers up in EStop and restarts the diameter only once it
   is Stopped) the radius must be the full roll's too, not the spool's. *)
{attribute 'test'}
FUNCTION_BLOCK TestDiameterCalcIsTheFullRollBeforeItsFirstRestart
VAR
    diameter : FB_DiameterCalc;
END_VAR
    diameter(lineSpeed := 0.0, unwindSpeed := 0.0, measure := FALSE, restart := FALSE,
             radiusMin := 0.3, radiusMax := 1.2, sampleTime := T#50ms);
    ASSERT_NEAR(1.2, diameter.radius, 0.0, 'not measured: the full roll');
    ASSERT_FALSE(diameter.measured, 'not measured');
END_FUNCTION_BLOCK


(* At R = 0.9 m, J = 2300 kg·m², ω = 27.8 rad/s, t = 800 N, p = 600 kPa, with J/R =
   2555.56 N·m·s²/m and the held torque R·t − B·ω = 720 − 69.5 = 650.5 N·m:
   accel      = 0.9·t·R²/J = 583.2/2300                        = 0.253565 m/s²
   decel      = (0.75·2160 − 650.5)/(J/R) = 969.5·0.9/2300     = 0.379370 m/s²
   tripDecel  = (0.9·2160 − 650.5)/(J/R) = 1293.5·0.9/2300     = 0.506152 m/s²
   eStopDecel = (3.6·600 + 69.5 − 0.9·400)/(J/R) = 1869.5·0.9/2300 = 0.731543 m/s²
   jerk       = MIN(0.25·2160, 650.5)/(3 s·J/R) = 540·0.9/6900 = 0.0704348 m/s³ *)
{attribute 'test'}
FUNCTION_BLOCK TestRampLimitsAtTheOperatingPoint
VAR
    limits : FB_RampLimits;
    data : ST_UnwindData;
    params : ST_RampParams;
END_VAR
    limits(radius := 0.9, inertia := 2300.0, unwindSpeed := 27.8, tension := 800.0,
           pressure := 600.0, data := data, params := params);
    ASSERT_NEAR(0.253565, limits.accel, 0.00001, 'accel: the inertia takes 0.9 of t');
    ASSERT_NEAR(0.379370, limits.decel, 0.00001, 'decel: 75 % of full brake');
    ASSERT_NEAR(0.506152, limits.tripDecel, 0.00001, 'tripDecel: 90 % of full brake');
    ASSERT_NEAR(0.731543, limits.eStopDecel, 0.00001, 'eStopDecel: the pressure now');
    ASSERT_NEAR(0.0704348, limits.jerk, 0.000001, 'jerk: 25 % of full brake in τ_EP');
    (* less tension held than the brake's reserve: the jerk follows the held torque,
       t = 500 N: held = 450 − 69.5 = 380.5 N·m, jerk = 380.5·0.9/6900 = 0.0496304 *)
    limits(tension := 500.0);
    ASSERT_NEAR(0.0496304, limits.jerk, 0.000001, 'jerk: the release of the held torque');
END_FUNCTION_BLOCK


(* The limits stay within the design rules: a light roll (J = 10 kg·m²) would allow huge
   rates and gets fAccelMax, fEStopDecelMax and fJerkMax; a very heavy one (J = 10⁶) gets
   fAccelMin and fJerkMin; a tension the stop brake cannot even hold (t = 2000 N at
   1.2 m: 2400 − 69.5 N·m held > 1620 N·m planned) plans fAccelMin. Lowering fAccelMax to
   0.2 clamps the operating point's 0.2536. *)
{attribute 'test'}
FUNCTION_BLOCK TestRampLimitsAreClampedToTheDesignRules
VAR
    limits : FB_RampLimits;
    data : ST_UnwindData;
    params : ST_RampParams;
END_VAR
    limits(radius := 0.9, inertia := 10.0, unwindSpeed := 0.0, tension := 800.0,
           pressure := 600.0, data := data, params := params);
    ASSERT_NEAR(0.5, limits.accel, 0.0, 'light roll: fAccelMax');
    ASSERT_NEAR(0.5, limits.decel, 0.0, 'light roll: fAccelMax for a stop');
    ASSERT_NEAR(2.0, limits.tripDecel, 0.0, 'light roll: fEStopDecelMax for a trip');
    ASSERT_NEAR(2.0, limits.eStopDecel, 0.0, 'light roll: fEStopDecelMax');
    ASSERT_NEAR(0.25, limits.jerk, 0.0, 'light roll: fJerkMax');
    limits(inertia := 1000000.0);
    ASSERT_NEAR(0.02, limits.accel, 0.0, 'heavy roll: fAccelMin');
    ASSERT_NEAR(0.02, limits.decel, 0.0, 'heavy roll: fAccelMin for a stop');
    ASSERT_NEAR(0.02, limits.tripDecel, 0.0, 'heavy roll: fAccelMin for a trip');
    ASSERT_NEAR(0.02, limits.eStopDecel, 0.0, 'heavy roll: fAccelMin for an E-stop');
    ASSERT_NEAR(0.01, limits.jerk, 0.0, 'heavy roll: fJerkMin');
    limits(radius := 1.2, inertia := 6753.0, unwindSpeed := 27.8, tension := 2000.0);
    ASSERT_NEAR(0.02, limits.decel, 0.0, 'more tension than the stop brake: fAccelMin');
    params.fAccelMax := 0.2;
    limits(radius := 0.9, inertia := 2300.0, unwindSpeed := 27.8, tension := 800.0,
           params := params);
    ASSERT_NEAR(0.2, limits.accel, 0.0, 'a lower fAccelMax clamps the operating point');
END_FUNCTION_BLOCK


(* From rest to 10 m/s at a = 0.25 m/s², j = 0.25 m/s³, Ts = 50 ms: the acceleration
   never above a, never changing by more than j·Ts = 0.0125 m/s² a call (rising at that
   rate over the first 20 calls), the speed rising and never above the target, landing
   on it exactly, the acceleration reaching 0 within the jerk limit (at the landing
   call or the next). The analytic S-curve takes V/a + a/j = 40 s +
   1 s = 41 s, 820 calls: within 4 calls. A stop from 10 m/s at d = 0.25 m/s² is the
   mirror image, landing on 0 exactly, never below it. *)
{attribute 'test'}
{attribute 'test_cycles' := '900'}
FUNCTION_BLOCK TestLineRampBetweenRestAnd10MetresPerSecond
VAR
    up : FB_LineRamp;
    down : FB_LineRamp;
    calls : INT;
    upLandedAt : INT;
    downLandedAt : INT;
    upAccelLast : REAL;
    upSpeedLast : REAL;
    downAccelLast : REAL;
    downSpeedLast : REAL := 10.0;
END_VAR
    calls := calls + 1;
    up(target := 10.0, accelMax := 0.25, decelMax := 0.25, jerkMax := 0.25,
       sampleTime := T#50ms, reset := calls = 1, resetSpeed := 0.0);
    ASSERT_TRUE(up.accel <= 0.25 + 0.000001, 'up: the acceleration within accelMax');
    ASSERT_TRUE(up.accel >= 0.0, 'up: no braking on the way');
    ASSERT_TRUE(ABS(up.accel - upAccelLast) <= 0.0125 + 0.000001, 'up: within the jerk');
    ASSERT_TRUE(up.speed <= 10.0, 'up: no overshoot');
    ASSERT_TRUE(up.speed >= upSpeedLast, 'up: the speed never falls');
    IF calls > 1 AND calls <= 21 THEN
        ASSERT_NEAR(0.0125 * INT_TO_REAL(calls - 1), up.accel, 0.00001, 'up: at full jerk');
    END_IF
    IF upLandedAt > 0 THEN
        ASSERT_NEAR(10.0, up.speed, 0.0, 'up: stays on the target');
        ASSERT_NEAR(0.0, up.accel, 0.0, 'up: landed, acceleration 0');
    END_IF
    IF upLandedAt = 0 AND up.speed = 10.0 THEN
        upLandedAt := calls - 1;          (* calls after the reset *)
    END_IF

    down(target := 0.0, accelMax := 0.25, decelMax := 0.25, jerkMax := 0.25,
         sampleTime := T#50ms, reset := calls = 1, resetSpeed := 10.0);
    ASSERT_TRUE(down.accel >= -0.25 - 0.000001, 'down: the deceleration within decelMax');
    ASSERT_TRUE(down.accel <= 0.0, 'down: no acceleration on the way');
    ASSERT_TRUE(ABS(down.accel - downAccelLast) <= 0.0125 + 0.000001, 'down: within the jerk');
    ASSERT_TRUE(down.speed >= 0.0, 'down: never below 0');
    ASSERT_TRUE(down.speed <= downSpeedLast, 'down: the speed never rises');
    IF downLandedAt > 0 THEN
        ASSERT_NEAR(0.0, down.accel, 0.0, 'down: stopped, acceleration 0');
    END_IF
    IF downLandedAt = 0 AND down.speed = 0.0 THEN
        downLandedAt := calls - 1;
    END_IF

    IF calls = 900 THEN
        ASSERT_TRUE(upLandedAt >= 816 AND upLandedAt <= 824, 'up: about 41 s, 820 calls');
        ASSERT_NEAR(0.0, down.speed, 0.0, 'down: at rest');
        ASSERT_TRUE(downLandedAt >= 816 AND downLandedAt <= 824, 'down: about 41 s, 820 calls');
    END_IF
    upAccelLast := up.accel;
    upSpeedLast := up.speed;
    downAccelLast := down.accel;
    downSpeedLast := down.speed;
END_FUNCTION_BLOCK


(* Accelerating at 0.25 m/s² towards 20 m/s, the target is lowered to 1 m/s, below the
   speed: after the reset and 99 calls, 0.0125·0.05·(1 + ... + 20) + 79·0.25·0.05
   = 0.13125 + 0.9875 = 1.11875 m/s. The acceleration turns around at the jerk limit,
   0.0125 m/s² less each call, through 0 after 20 calls; the speed peaks at
   1.11875 + 0.0125·0.05·(1 + ... + 19) = 1.2375 m/s (a²/(2j) = 0.125 m/s in continuous
   time, less a·Ts/2 of forward Euler) and comes down onto 1 m/s exactly, never below it,
   never faster than the jerk. *)
{attribute 'test'}
{attribute 'test_cycles' := '400'}
FUNCTION_BLOCK TestLineRampTurnsAroundAtTheJerkLimit
VAR
    ramp : FB_LineRamp;
    calls : INT;
    target : REAL := 20.0;
    accelLast : REAL;
    speedPeak : REAL;
    landed : BOOL;
END_VAR
    calls := calls + 1;
    IF calls = 101 THEN
        target := 1.0;
    END_IF
    ramp(target := target, accelMax := 0.25, decelMax := 0.25, jerkMax := 0.25,
         sampleTime := T#50ms, reset := calls = 1, resetSpeed := 0.0);
    ASSERT_TRUE(ABS(ramp.accel - accelLast) <= 0.0125 + 0.000001, 'within the jerk');
    IF calls = 100 THEN
        ASSERT_NEAR(1.11875, ramp.speed, 0.0001, 'the speed when the target drops');
        ASSERT_NEAR(0.25, ramp.accel, 0.0, 'at full acceleration');
    ELSIF calls > 100 AND calls <= 120 THEN
        ASSERT_NEAR(0.25 - 0.0125 * INT_TO_REAL(calls - 100), ramp.accel, 0.00001,
                    'the acceleration falls at the jerk limit');
    END_IF
    IF calls > 100 THEN
        speedPeak := MAX(speedPeak, ramp.speed);
        ASSERT_TRUE(ramp.speed >= 1.0, 'no undershoot of the new target');
    END_IF
    IF landed THEN                    (* from the call after the landing *)
        ASSERT_NEAR(1.0, ramp.speed, 0.0, 'on the new target');
        ASSERT_NEAR(0.0, ramp.accel, 0.0, 'at rest on it');
    END_IF
    IF calls = 400 THEN
        ASSERT_TRUE(landed, 'landed on the lowered target');
        ASSERT_NEAR(1.2375, speedPeak, 0.0005, 'the peak: 0.11875 m/s above');
    END_IF
    accelLast := ramp.accel;
    IF calls > 100 AND ramp.speed = 1.0 THEN
        landed := TRUE;
    END_IF
END_FUNCTION_BLOCK


(* The landing call may come from an acceleration above j·Ts = 0.0125 m/s² (the ramp to
   10 m/s lands from 0.01258 m/s², the one to 2.2125 m/s from 0.0250): the acceleration
   must still fall within the jerk limit, reaching 0 at the next call. *)
{attribute 'test'}
{attribute 'test_cycles' := '900'}
FUNCTION_BLOCK TestLineRampLandsWithinTheJerk
VAR
    rampTo10 : FB_LineRamp;
    rampTo2 : FB_LineRamp;
    calls : INT;
    accelLastTo10 : REAL;
    accelLastTo2 : REAL;
END_VAR
    calls := calls + 1;
    rampTo10(target := 10.0, accelMax := 0.25, decelMax := 0.25, jerkMax := 0.25,
             sampleTime := T#50ms, reset := calls = 1, resetSpeed := 0.0);
    rampTo2(target := 2.2125, accelMax := 0.25, decelMax := 0.25, jerkMax := 0.25,
            sampleTime := T#50ms, reset := calls = 1, resetSpeed := 0.0);
    ASSERT_TRUE(ABS(rampTo10.accel - accelLastTo10) <= 0.0125 + 0.000001,
                'to 10 m/s: within the jerk, landing included');
    ASSERT_TRUE(ABS(rampTo2.accel - accelLastTo2) <= 0.0125 + 0.000001,
                'to 2.2125 m/s: within the jerk, landing included');
    IF calls = 900 THEN
        ASSERT_NEAR(10.0, rampTo10.speed, 0.0, 'landed on 10 m/s');
        ASSERT_NEAR(2.2125, rampTo2.speed, 0.0, 'landed on 2.2125 m/s');
    END_IF
    accelLastTo10 := rampTo10.accel;
    accelLastTo2 := rampTo2.accel;
END_FUNCTION_BLOCK


(* reset sets the speed to resetSpeed with no acceleration, whatever the ramp did; a
   target that is not a number >= 0 (negative, NaN) does the same. *)
{attribute 'test'}
FUNCTION_BLOCK TestLineRampReset
VAR
    ramp : FB_LineRamp;
    i : INT;
    zero : REAL;
END_VAR
    FOR i := 1 TO 40 DO
        ramp(target := 10.0, accelMax := 0.25, decelMax := 0.25, jerkMax := 0.25,
             sampleTime := T#50ms);
    END_FOR
    ASSERT_NEAR(0.25, ramp.accel, 0.0, 'ramping');
    ramp(reset := TRUE, resetSpeed := 3.0);
    ASSERT_NEAR(3.0, ramp.speed, 0.0, 'reset: resetSpeed');
    ASSERT_NEAR(0.0, ramp.accel, 0.0, 'reset: no acceleration');
    ramp(reset := FALSE);
    ASSERT_NEAR(0.0125, ramp.accel, 0.00001, 'on from there at the jerk limit');
    ASSERT_NEAR(3.000625, ramp.speed, 0.000001, 'and from 3 m/s');
    ramp(target := -1.0, resetSpeed := 2.0);
    ASSERT_NEAR(2.0, ramp.speed, 0.0, 'a negative target: resetSpeed');
    ASSERT_NEAR(0.0, ramp.accel, 0.0, 'a negative target: no acceleration');
    ramp(target := zero / zero, resetSpeed := 4.0);   (* REAL 0/0 is NaN in stplc *)
    ASSERT_NEAR(4.0, ramp.speed, 0.0, 'a NaN target: resetSpeed');
END_FUNCTION_BLOCK


(* Zero acceleration: V = (R·t − B·ω)/216 = (720 − 69.5)/216 = 3.011574 V, torque
   650.5 N·m, with either kind of acceleration. A measured acceleration of 0.2 m/s²
   acts at once, without a lead term: the inertia takes J/R·a = 2555.556·0.2 =
   511.111 N·m, torque 139.389 N·m, V = 0.645319 V, on the first call and the next. *)
{attribute 'test'}
FUNCTION_BLOCK TestBrakeFeedForwardAtConstantSpeedAndMeasured
VAR
    feedForward : FB_BrakeFeedForward;
    measured : FB_BrakeFeedForward;
    data : ST_UnwindData;
END_VAR
    feedForward(tension := 800.0, radius := 0.9, inertia := 2300.0, unwindSpeed := 27.8,
                lineAccel := 0.0, measured := FALSE, data := data, sampleTime := T#50ms);
    ASSERT_NEAR(650.5, feedForward.torque, 0.001, 'R·t − B·ω');
    ASSERT_NEAR(3.011574, feedForward.voltage, 0.00001, 'the torque over 216 N·m/V');
    feedForward(measured := TRUE);
    ASSERT_NEAR(3.011574, feedForward.voltage, 0.00001, 'measured: the same');
    feedForward(tension := 400.0, unwindSpeed := 0.0, measured := FALSE);
    ASSERT_NEAR(1.666667, feedForward.voltage, 0.00001, 'at rest, 400 N: 360/216');
    measured(tension := 800.0, radius := 0.9, inertia := 2300.0, unwindSpeed := 27.8,
             lineAccel := 0.2, measured := TRUE, data := data, sampleTime := T#50ms);
    ASSERT_NEAR(0.2, measured.accel, 0.0, 'the acceleration as measured');
    ASSERT_NEAR(139.3889, measured.torque, 0.001, 'R·t − B·ω − J/R·a');
    ASSERT_NEAR(0.645319, measured.voltage, 0.00001, 'the inertia term at once');
    measured(lineAccel := 0.2);
    ASSERT_NEAR(0.645319, measured.voltage, 0.00001, 'no lead term on a measurement');
END_FUNCTION_BLOCK


(* A reference step to 0.2 m/s² passes the drive's 1 s lag: Ts/(T+Ts) = 1/21, so the web
   sees a1 = 0.2/21 = 0.0095238 m/s² on the first call, then a2 = 0.0185941. The E/P's
   3 s lag is inverted: V = V0 − τ·(J/R)·(a_k − a_k−1)/Ts/216, the first call
   (650.5 − 2555.556·a1)/216 − 3·2555.556·a1/0.05/216 = 2.898895 − 6.760728
   = −3.861834 V, the second 3.011574 − 11.83128·a2 − 709.877·(a2 − a1) = −3.647207 V.
   After 20 s (400 calls, (20/21)^400 ≈ 3·10⁻⁹) the acceleration is 0.2 m/s², the lead
   term gone and the voltage the measured case's 0.645319 V. *)
{attribute 'test'}
FUNCTION_BLOCK TestBrakeFeedForwardReferenceIsDelayedAndLed
VAR
    feedForward : FB_BrakeFeedForward;
    data : ST_UnwindData;
    i : INT;
END_VAR
    feedForward(tension := 800.0, radius := 0.9, inertia := 2300.0, unwindSpeed := 27.8,
                lineAccel := 0.2, measured := FALSE, data := data, sampleTime := T#50ms);
    ASSERT_NEAR(0.0095238, feedForward.accel, 0.0000005, 'the drive lag: 1/21 of the step');
    ASSERT_NEAR(626.1614, feedForward.torque, 0.001, 'the torque at the delayed accel');
    ASSERT_NEAR(-3.861834, feedForward.voltage, 0.0001, 'V0 and the lead term');
    feedForward(lineAccel := 0.2);
    ASSERT_NEAR(0.0185941, feedForward.accel, 0.0000005, 'the second lag step');
    ASSERT_NEAR(-3.647207, feedForward.voltage, 0.0001, 'the lead term of the second step');
    FOR i := 3 TO 400 DO
        feedForward(lineAccel := 0.2);
    END_FOR
    ASSERT_NEAR(0.2, feedForward.accel, 0.00001, 'the drive has caught up');
    ASSERT_NEAR(0.645319, feedForward.voltage, 0.0001, 'no lead left at constant accel');
END_FUNCTION_BLOCK
