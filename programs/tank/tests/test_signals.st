(*
    tests/test_signals.st
    ST unit tests of the signal blocks: 4..20 mA scaling (4 mA = 0, 20 mA = 27648 counts,
    1728 counts per mA), the NAMUR NE 43 limits, the stuck detector and the output.
*)
{attribute 'test'}
FUNCTION_BLOCK TestTransmitterScaling
VAR
    lt : FB_Transmitter420;
END_VAR
    lt(raw := 0, engMin := 0.0, engMax := 2.0);
    ASSERT_NEAR(4.0, lt.current, 0.00001, '0 counts is 4 mA');
    ASSERT_NEAR(0.0, lt.value, 0.00001, '4 mA is 0 m');
    lt(raw := 27648);
    ASSERT_NEAR(20.0, lt.current, 0.00001, '27648 counts is 20 mA');
    ASSERT_NEAR(2.0, lt.value, 0.00001, '20 mA is 2 m');
    lt(raw := 13824);
    ASSERT_NEAR(1.0, lt.value, 0.00001, 'mid-range');
    lt(raw := 16589);
    ASSERT_NEAR(1.2000145, lt.value, 0.00001, '16589 counts: 13.6001 mA');
    ASSERT_FALSE(lt.invalid, 'in range');
END_FUNCTION_BLOCK


(* NE 43: 3.6 mA is -691.2 counts, 21 mA is 29376 counts. A wire break (0 mA, -6912)
   is invalid at once, holds the last valid value, and is a fault after 500 ms: on the
   51st scan at 10 ms. *)
{attribute 'test'}
{attribute 'test_cycles' := '60'}
FUNCTION_BLOCK TestTransmitterLimitsAndWireBreak
VAR
    lt : FB_Transmitter420;
    scans : INT;
END_VAR
    scans := scans + 1;
    IF scans = 1 THEN
        lt(raw := -691, engMin := 0.0, engMax := 2.0);
        ASSERT_FALSE(lt.invalid, '3.6001 mA is valid');
        lt(raw := -692);
        ASSERT_TRUE(lt.wireBreak, '3.5995 mA is a failure current');
        lt(raw := 29376);
        ASSERT_FALSE(lt.invalid, '21.0 mA is valid');
        lt(raw := 29377);
        ASSERT_TRUE(lt.invalid, 'above 21 mA is a failure current');
        ASSERT_FALSE(lt.wireBreak, 'but no wire break');
        lt(raw := 13824);
    ELSE
        lt(raw := -6912);
        ASSERT_TRUE(lt.wireBreak, '0 mA');
        ASSERT_NEAR(1.0, lt.value, 0.00001, 'the last valid value');
        IF scans = 51 THEN
            ASSERT_FALSE(lt.fault, 'invalid for 490 ms');
        ELSIF scans = 52 THEN
            ASSERT_TRUE(lt.fault, 'invalid for 500 ms');
            TEST_FINISHED();
        END_IF
    END_IF
END_FUNCTION_BLOCK


(* Counts unchanged for stuckTime (here 200 ms) are stuck: the time runs from the first
   scan that repeats the counts before it (scan 2, so stuck on scan 22). A change of one
   count (scan 25, and back on 26) restarts it from scan 27: stuck again on scan 47. *)
{attribute 'test'}
{attribute 'test_cycles' := '60'}
FUNCTION_BLOCK TestStuckDetector
VAR
    detector : FB_StuckDetector;
    scans : INT;
END_VAR
    scans := scans + 1;
    IF scans = 25 THEN
        detector(raw := 1001, stuckTime := T#200ms);
    ELSE
        detector(raw := 1000, stuckTime := T#200ms);
    END_IF
    IF scans = 21 THEN
        ASSERT_FALSE(detector.stuck, 'unchanged for 190 ms');
    ELSIF scans = 22 THEN
        ASSERT_TRUE(detector.stuck, 'unchanged for 200 ms');
    ELSIF scans = 26 THEN
        ASSERT_FALSE(detector.stuck, 'one count moved');
    ELSIF scans = 46 THEN
        ASSERT_FALSE(detector.stuck, 'unchanged again for 190 ms');
    ELSIF scans = 47 THEN
        ASSERT_TRUE(detector.stuck, 'and stuck again');
        TEST_FINISHED();
    END_IF
END_FUNCTION_BLOCK


{attribute 'test'}
FUNCTION_BLOCK TestAnalogOut
VAR
    out : FB_AnalogOut420;
END_VAR
    out(value := 0.0, engMin := 0.0, engMax := 100.0);
    ASSERT_EQUAL(0, out.raw, '0 % is 4 mA');
    out(value := 100.0);
    ASSERT_EQUAL(27648, out.raw, '100 % is 20 mA');
    out(value := 53.2);
    ASSERT_EQUAL(14709, out.raw, '53.2 % rounds to 14708.7 -> 14709');
    out(value := 150.0);
    ASSERT_EQUAL(27648, out.raw, 'clamped above');
    out(value := -5.0);
    ASSERT_EQUAL(0, out.raw, 'clamped below');
END_FUNCTION_BLOCK
