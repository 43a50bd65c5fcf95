(*
    tests/test_supervision.st
    ST unit tests of the winder's supervision: FB_AlarmWord (signals.st), the load
    cell's plausibility FB_TensionSensor and the regulator FB_TensionControl as a whole
    (tension_regulator.st), and the HMI's request check F_ValidateReal
    (machine_control.st). Expected values and timings are worked out by hand from the
    blocks' headers; the timed tests scan at the Control task's 50 ms
    (test_period), so a TON of 200 ms is done on the 5th call with its input TRUE.
*)

(* ISA-18.2, bit by bit: an alarm rises with its cause and stays after it; an
   acknowledgement while the cause is there does not clear it but counts once the cause
   has gone; a cause that rises again needs a new acknowledgement. One ack serves every
   alarm, each clearing when its own cause has gone. Bits 0 (16#1) and 3 (16#8). *)
{attribute 'test'}
FUNCTION_BLOCK TestAlarmWordNeedsTheCauseGoneAndAnAck
VAR
    word : FB_AlarmWord;
END_VAR
    word(causes := 0, ack := FALSE);
    ASSERT_EQUAL(DWORD#0, word.alarms, 'no cause: no alarm');
    word(causes := 16#1, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#1, word.alarms, 'raised with its cause');
    ASSERT_EQUAL(DWORD#0, word.acked, 'not acknowledged yet');
    word(causes := 0, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#1, word.alarms, 'stays after the cause went');
    word(causes := 0, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#1, word.alarms, 'still there without an acknowledgement');
    word(causes := 0, ack := TRUE);
    ASSERT_EQUAL(DWORD#0, word.alarms, 'acknowledged with the cause gone: cleared');

    word(causes := 16#1, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#1, word.alarms, 'raised again');
    ASSERT_EQUAL(DWORD#0, word.acked, 'the old acknowledgement does not count');
    word(causes := 16#1, ack := TRUE);
    ASSERT_EQUAL(DWORD#16#1, word.alarms, 'an ack with the cause present does not clear');
    ASSERT_EQUAL(DWORD#16#1, word.acked, 'but it is recorded');
    word(causes := 16#1, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#1, word.alarms, 'still caused');
    word(causes := 0, ack := FALSE);
    ASSERT_EQUAL(DWORD#0, word.alarms, 'the earlier acknowledgement counts once it goes');

    word(causes := 16#1, ack := FALSE);
    word(causes := 0, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#1, word.alarms, 'a new cause after a clear needs a new ack');
    word(causes := 0, ack := TRUE);
    ASSERT_EQUAL(DWORD#0, word.alarms, 'which clears it');

    (* two alarms: one ack, each clears as its own cause goes *)
    word(causes := 16#9, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#9, word.alarms, 'bits 0 and 3 raised');
    word(causes := 16#8, ack := TRUE);
    ASSERT_EQUAL(DWORD#16#8, word.alarms, 'bit 0 (cause gone) cleared, bit 3 (present) not');
    word(causes := 16#9, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#9, word.alarms, 'bit 0 rises again');
    ASSERT_EQUAL(DWORD#16#8, word.acked, 'only bit 3 is acknowledged');
    word(causes := 0, ack := FALSE);
    ASSERT_EQUAL(DWORD#16#1, word.alarms, 'bit 3 clears on its ack, bit 0 needs a new one');
    word(causes := 0, ack := TRUE);
    ASSERT_EQUAL(DWORD#0, word.alarms, 'all clear');
END_FUNCTION_BLOCK


(* The filter at 0.1 s and 50 ms: Ts/(T+Ts) = 1/3. The first sample sets the value
   (800 N), 830 N gives 810 N, then 816.667 N. A card fault marks the sample bad and
   keeps the value; the next good 830 N goes on from it: 816.667 + 13.333/3 = 821.111 N. *)
{attribute 'test'}
FUNCTION_BLOCK TestTensionSensorFiltersGoodSamplesAndKeepsThemOnACardFault
VAR
    sensor : FB_TensionSensor;
END_VAR
    sensor(reading := 800.0, readingFault := FALSE, supervise := TRUE, model := 800.0,
           modelValid := FALSE, sampleTime := T#50ms);
    ASSERT_TRUE(sensor.sampleGood, 'a good reading');
    ASSERT_NEAR(800.0, sensor.value, 0.0, 'the first sample at once');
    sensor(reading := 830.0);
    ASSERT_NEAR(810.0, sensor.value, 0.001, 'one third of the step');
    sensor(reading := 830.0);
    ASSERT_NEAR(816.6667, sensor.value, 0.001, 'and another third of the rest');
    sensor(reading := 0.0, readingFault := TRUE);
    ASSERT_FALSE(sensor.sampleGood, 'a card fault: a bad sample');
    ASSERT_NEAR(816.6667, sensor.value, 0.001, 'the last good value kept');
    ASSERT_FALSE(sensor.fault, 'one bad sample is no fault yet');
    sensor(reading := 830.0, readingFault := FALSE);
    ASSERT_TRUE(sensor.sampleGood, 'good again');
    ASSERT_NEAR(821.1111, sensor.value, 0.001, 'filtering on from the kept value');
END_FUNCTION_BLOCK


(* jumpLimit 600 N from the last good sample, while supervised: 800 -> 1401 N is bad
   (and 800 N stays the reference), 800 -> 1400 N is good (value 800 + 600/3 = 1000 N).
   Unsupervised, 800 -> 1500 N is good: 800 + 700/3 = 1033.333 N. *)
{attribute 'test'}
FUNCTION_BLOCK TestTensionSensorJumpLimitOnlyWhileSupervised
VAR
    supervised : FB_TensionSensor;
    unsupervised : FB_TensionSensor;
END_VAR
    supervised(reading := 800.0, supervise := TRUE, sampleTime := T#50ms);
    supervised(reading := 1401.0);
    ASSERT_FALSE(supervised.sampleGood, 'a jump of 601 N: bad');
    ASSERT_NEAR(800.0, supervised.value, 0.0, 'the last good value kept');
    supervised(reading := 1400.0);
    ASSERT_TRUE(supervised.sampleGood, '600 N from the last good sample: good');
    ASSERT_NEAR(1000.0, supervised.value, 0.001, 'filtered');
    unsupervised(reading := 800.0, supervise := FALSE, sampleTime := T#50ms);
    unsupervised(reading := 1500.0);
    ASSERT_TRUE(unsupervised.sampleGood, 'unsupervised: any jump is good');
    ASSERT_NEAR(1033.333, unsupervised.value, 0.001, 'filtered');
END_FUNCTION_BLOCK


(* faultDelay 200 ms of bad samples at 50 ms: bad from call 3 (t = 100 ms), fault on the
   5th bad call, call 7 (t = 300 ms), not before; a good sample ends it (the latch is
   the regulator's FB_AlarmWord). *)
{attribute 'test'}
{attribute 'test_cycles' := '10'}
{attribute 'test_period' := 'T#50ms'}
FUNCTION_BLOCK TestTensionSensorFaultAfterFaultDelay
VAR
    sensor : FB_TensionSensor;
    calls : INT;
END_VAR
    calls := calls + 1;
    sensor(reading := 800.0, readingFault := calls >= 3 AND calls <= 8, supervise := TRUE,
           sampleTime := T#50ms);
    IF calls <= 6 THEN
        ASSERT_FALSE(sensor.fault, 'before 200 ms of bad samples');
    ELSIF calls <= 8 THEN
        ASSERT_TRUE(sensor.fault, '200 ms of bad samples: fault');
    ELSE
        ASSERT_FALSE(sensor.fault, 'a good sample again');
    END_IF
END_FUNCTION_BLOCK


(* Against the model, the band is MAX(300 N, 0.3·model): at 800 N the band is 300 N, so
   1150 N (350 N off) is implausible and 1050 N (250 N) is not; at 1500 N it is 450 N,
   so 1040 N (460 N off) is implausible and 1060 N (440 N) is not. Constant readings are
   their own filtered value. fault after plausibilityDelay, 1 s: implausible from call 1
   (t = 0), fault on call 21 (t = 1 s). Without a valid model nothing is implausible. *)
{attribute 'test'}
{attribute 'test_cycles' := '30'}
{attribute 'test_period' := 'T#50ms'}
FUNCTION_BLOCK TestTensionSensorImplausibleAgainstTheModel
VAR
    beyondBand : FB_TensionSensor;
    withinBand : FB_TensionSensor;
    beyondShare : FB_TensionSensor;
    withinShare : FB_TensionSensor;
    noModel : FB_TensionSensor;
    calls : INT;
END_VAR
    calls := calls + 1;
    beyondBand(reading := 1150.0, supervise := TRUE, model := 800.0, modelValid := TRUE,
               sampleTime := T#50ms);
    withinBand(reading := 1050.0, supervise := TRUE, model := 800.0, modelValid := TRUE,
               sampleTime := T#50ms);
    beyondShare(reading := 1040.0, supervise := TRUE, model := 1500.0, modelValid := TRUE,
                sampleTime := T#50ms);
    withinShare(reading := 1060.0, supervise := TRUE, model := 1500.0, modelValid := TRUE,
                sampleTime := T#50ms);
    noModel(reading := 1150.0, supervise := TRUE, model := 800.0, modelValid := FALSE,
            sampleTime := T#50ms);
    ASSERT_TRUE(beyondBand.implausible, '350 N off an 800 N model');
    ASSERT_TRUE(beyondShare.implausible, '460 N off a 1500 N model');
    ASSERT_FALSE(withinBand.implausible, '250 N off: within 300 N');
    ASSERT_FALSE(withinShare.implausible, '440 N off: within 0.3 of 1500 N');
    ASSERT_FALSE(noModel.implausible, 'no valid model: no plausibility check');
    ASSERT_FALSE(withinBand.fault OR withinShare.fault OR noModel.fault, 'never a fault');
    IF calls <= 20 THEN
        ASSERT_FALSE(beyondBand.fault OR beyondShare.fault, 'less than 1 s implausible');
    ELSE
        ASSERT_TRUE(beyondBand.fault, '1 s implausible: fault');
        ASSERT_TRUE(beyondShare.fault, '1 s implausible: fault');
    END_IF
    ASSERT_TRUE(beyondBand.sampleGood, 'an implausible sample is still used');
END_FUNCTION_BLOCK


(* F_ValidateReal(min, max, clamp, request, inEffect) on the tension setpoint's range
   100..1500 N with 800 N in effect. Returns TRUE when refused; the request always ends
   as the value in effect. NaN is 0.0/0.0 and ±INF ±1.0/0.0 of REAL variables: stplc
   divides REALs by zero as the FPU does (docs/semantics.md), without a fault. *)
{attribute 'test'}
FUNCTION_BLOCK TestValidateRealClampsRefusesAndWritesBack
VAR
    request : REAL;
    inEffect : REAL;
    refused : BOOL;
    zero : REAL;
    nan : REAL;
    inf : REAL;
END_VAR
    nan := zero / zero;
    inf := 1.0 / zero;
    ASSERT_FALSE(nan = nan, 'nan is a NaN: unequal to itself');
    ASSERT_TRUE(inf > 3.4E38 AND -inf < -3.4E38, 'inf is infinite');

    inEffect := 800.0;
    request := 500.0;
    refused := F_ValidateReal(100.0, 1500.0, TRUE, request, inEffect);
    ASSERT_FALSE(refused, 'in range: accepted');
    ASSERT_NEAR(500.0, inEffect, 0.0, 'in range: in effect');
    request := 1500.0;
    refused := F_ValidateReal(100.0, 1500.0, FALSE, request, inEffect);
    ASSERT_FALSE(refused, 'at the maximum, not clamping: accepted');
    ASSERT_NEAR(1500.0, inEffect, 0.0, 'the maximum in effect');

    inEffect := 800.0;
    request := 2000.0;
    refused := F_ValidateReal(100.0, 1500.0, TRUE, request, inEffect);
    ASSERT_FALSE(refused, 'beyond the range, clamping: accepted');
    ASSERT_NEAR(1500.0, inEffect, 0.0, 'clamped to the maximum');
    ASSERT_NEAR(1500.0, request, 0.0, 'and written back to the request');
    request := 50.0;
    refused := F_ValidateReal(100.0, 1500.0, TRUE, request, inEffect);
    ASSERT_NEAR(100.0, inEffect, 0.0, 'clamped to the minimum');
    ASSERT_NEAR(100.0, request, 0.0, 'written back');

    inEffect := 800.0;
    request := 2000.0;
    refused := F_ValidateReal(100.0, 1500.0, FALSE, request, inEffect);
    ASSERT_TRUE(refused, 'beyond the range, not clamping: refused');
    ASSERT_NEAR(800.0, inEffect, 0.0, 'the value in effect kept');
    ASSERT_NEAR(800.0, request, 0.0, 'and written back to the request');
    request := 99.9;
    refused := F_ValidateReal(100.0, 1500.0, FALSE, request, inEffect);
    ASSERT_TRUE(refused, 'just below the minimum: refused');
    ASSERT_NEAR(800.0, request, 0.0, 'written back');

    request := nan;
    refused := F_ValidateReal(100.0, 1500.0, TRUE, request, inEffect);
    ASSERT_TRUE(refused, 'NaN, clamping: refused');
    ASSERT_NEAR(800.0, inEffect, 0.0, 'NaN: the value in effect kept');
    ASSERT_NEAR(800.0, request, 0.0, 'NaN: written back');
    request := nan;
    ASSERT_TRUE(F_ValidateReal(100.0, 1500.0, FALSE, request, inEffect), 'NaN, not clamping');
    ASSERT_NEAR(800.0, inEffect, 0.0, 'NaN, not clamping: kept');
    request := inf;
    ASSERT_TRUE(F_ValidateReal(100.0, 1500.0, TRUE, request, inEffect), '+INF, clamping');
    ASSERT_NEAR(800.0, inEffect, 0.0, '+INF is not clamped to the maximum');
    ASSERT_NEAR(800.0, request, 0.0, '+INF: written back');
    request := -inf;
    ASSERT_TRUE(F_ValidateReal(100.0, 1500.0, TRUE, request, inEffect), '-INF, clamping');
    ASSERT_NEAR(800.0, inEffect, 0.0, '-INF is not clamped to the minimum');
    request := inf;
    ASSERT_TRUE(F_ValidateReal(100.0, 1500.0, FALSE, request, inEffect), '+INF, not clamping');
    ASSERT_NEAR(800.0, request, 0.0, '+INF, not clamping: written back');
END_FUNCTION_BLOCK


(* Power-up: stopKind starts as after an E-stop, and with the E-stop circuit open
   (bEStopOk FALSE) the regulator stays in EStop, permits no start, removes the drive's
   enable (the roll stands still) and does not run the drive. *)
{attribute 'test'}
{attribute 'test_cycles' := '5'}
{attribute 'test_period' := 'T#50ms'}
FUNCTION_BLOCK TestTensionControlPowersUpInEStop
VAR
    control : FB_TensionControl;
    inputs : ST_WinderInputs;
    settings : ST_WinderSettings;
    params : ST_TensionParams;
END_VAR
    control(inputs := inputs, settings := settings, params := params, sampleTime := T#50ms);
    ASSERT_EQUAL(E_MachineState.EStop, control.status.eMachineState, 'in EStop');
    ASSERT_EQUAL(E_StopKind.EStop, control.status.eStopKind, 'an E-stop stop');
    ASSERT_TRUE(control.status.bEStopActive, 'the E-stop is active');
    ASSERT_FALSE(control.status.bStartPermitted, 'no start');
    ASSERT_FALSE(control.outputs.bDriveRun, 'the drive does not run');
    ASSERT_FALSE(control.outputs.bDriveEnable, 'the drive is not enabled');
END_FUNCTION_BLOCK


(* With the E-stop circuit closed at standstill (all speeds 0, the encoder still), the
   E-stop ends and the line is Stopped; a start is permitted once the brake holds the
   standstill pressure, 2 V·60 kPa/V = 120 kPa: 3318 counts of 27648 for 1000 kPa
   (120.009 kPa, within the 15 kPa band). With no pressure it is not. *)
{attribute 'test'}
{attribute 'test_cycles' := '4'}
{attribute 'test_period' := 'T#50ms'}
FUNCTION_BLOCK TestTensionControlPermitsAStartAtTheHoldPressure
VAR
    atHold : FB_TensionControl;
    noPressure : FB_TensionControl;
    inputs : ST_WinderInputs;
    settings : ST_WinderSettings;
    params : ST_TensionParams;
    calls : INT;
END_VAR
    calls := calls + 1;
    inputs.bEStopOk := TRUE;
    inputs.nPressure := 3318;
    atHold(inputs := inputs, settings := settings, params := params, sampleTime := T#50ms);
    inputs.nPressure := 0;
    noPressure(inputs := inputs, settings := settings, params := params, sampleTime := T#50ms);
    ASSERT_FALSE(atHold.status.bEStopActive, 'the E-stop circuit is closed');
    ASSERT_EQUAL(E_MachineState.Stopped, atHold.status.eMachineState, 'Stopped');
    ASSERT_EQUAL(E_StopKind.None, atHold.status.eStopKind, 'the E-stop has ended');
    ASSERT_EQUAL(E_MachineState.Stopped, noPressure.status.eMachineState, 'Stopped too');
    ASSERT_FALSE(noPressure.status.bStartPermitted, 'no hold pressure: no start');
    IF calls >= 2 THEN
        ASSERT_TRUE(atHold.status.bStartPermitted, 'at the hold pressure: a start permitted');
    END_IF
    ASSERT_FALSE(atHold.outputs.bDriveRun, 'no run requested: the drive does not run');
END_FUNCTION_BLOCK


(* The line started (run from call 3) with 800 N on the load cell (13107 counts of 32767
   for 2000 N); from call 8 (t = 350 ms) its card reports Error (bit 6): the 200 ms of
   bad samples end on the 5th bad call, call 12, with the load cell's alarm (bit 0 of
   dwAlarms) and a trip (a fault stop). The card good again from call 14, the alarm stays until the
   acknowledge press on call 16. *)
{attribute 'test'}
{attribute 'test_cycles' := '17'}
{attribute 'test_period' := 'T#50ms'}
FUNCTION_BLOCK TestTensionControlLoadCellCardErrorWhileMoving
VAR
    control : FB_TensionControl;
    inputs : ST_WinderInputs;
    settings : ST_WinderSettings;
    params : ST_TensionParams;
    calls : INT;
END_VAR
    calls := calls + 1;
    inputs.bEStopOk := TRUE;
    inputs.nPressure := 3318;
    inputs.nTension := 13107;
    settings.bRun := calls >= 3;
    IF calls >= 8 AND calls < 14 THEN
        inputs.wTensionStatus := CARD_STATUS_ERROR;
    ELSE
        inputs.wTensionStatus := 0;
    END_IF
    IF calls = 16 THEN
        settings.nAckCount := settings.nAckCount + 1;
    END_IF
    control(inputs := inputs, settings := settings, params := params, sampleTime := T#50ms);
    IF calls >= 4 AND calls < 12 THEN
        ASSERT_TRUE(control.status.eMachineState = E_MachineState.Accelerating
                    OR control.status.eMachineState = E_MachineState.Running,
                    'the line runs up');
        ASSERT_TRUE(control.outputs.bDriveRun, 'the drive runs');
    END_IF
    IF calls < 12 THEN
        ASSERT_EQUAL(DWORD#0, control.status.dwAlarms, 'less than 200 ms of bad samples');
        ASSERT_FALSE(control.status.bTripped, 'not tripped');
    ELSIF calls < 16 THEN
        ASSERT_EQUAL(DWORD#1, control.status.dwAlarms, 'the load cell alarm, bit 0 alone');
        ASSERT_TRUE(control.status.bTripped, 'tripped');
        ASSERT_EQUAL(E_StopKind.Trip, control.status.eStopKind, 'a fault stop');
    ELSE
        ASSERT_EQUAL(DWORD#0, control.status.dwAlarms AND DWORD#1, 'acknowledged, the cause gone');
    END_IF
END_FUNCTION_BLOCK
