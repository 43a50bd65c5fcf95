(*
    tests/test_alarm.st
    ST unit tests of FB_Alarm: its ISA-18.2 states, latching and acknowledgement. The test
    scans every 10 ms, so an on-delay of 50 ms is done on the 6th scan of the condition.
*)
{attribute 'test'}
{attribute 'test_cycles' := '50'}
FUNCTION_BLOCK TestAlarmLatchesUntilAcknowledged
VAR
    alarm : FB_Alarm;
    scans : INT;
END_VAR
    scans := scans + 1;
    alarm(condition := (scans >= 1 AND scans < 10) OR (scans >= 20 AND scans < 35),
          delay := T#50ms, ack := scans = 15 OR scans = 30);
    IF scans = 5 THEN
        ASSERT_EQUAL(E_AlarmState#Normal, alarm.state, 'within the delay');
    ELSIF scans = 6 THEN
        ASSERT_EQUAL(E_AlarmState#ActiveUnacked, alarm.state, 'after the delay');
        ASSERT_TRUE(alarm.latched, 'on the list');
    ELSIF scans = 12 THEN
        ASSERT_EQUAL(E_AlarmState#ClearedUnacked, alarm.state, 'cleared, not acknowledged');
        ASSERT_TRUE(alarm.latched, 'still on the list');
        ASSERT_FALSE(alarm.active, 'not active');
    ELSIF scans = 15 THEN
        ASSERT_EQUAL(E_AlarmState#Normal, alarm.state, 'acknowledged after it cleared');
        ASSERT_FALSE(alarm.latched, 'off the list');
    ELSIF scans = 30 THEN
        ASSERT_EQUAL(E_AlarmState#ActiveAcked, alarm.state, 'acknowledged while active');
        ASSERT_TRUE(alarm.latched, 'on the list while active');
    ELSIF scans = 35 THEN
        ASSERT_EQUAL(E_AlarmState#Normal, alarm.state, 'acknowledged: cleared at once');
        ASSERT_EQUAL(UDINT#2, alarm.count, 'two activations');
    END_IF
END_FUNCTION_BLOCK


(* A press in the scan the alarm comes up does not acknowledge it: the operator cannot
   have seen it; holding the button does not acknowledge later ones either (an edge). *)
{attribute 'test'}
{attribute 'test_cycles' := '4'}
FUNCTION_BLOCK TestAlarmAcknowledgeIsAnEdgeBeforeActivation
VAR
    alarm : FB_Alarm;
    scans : INT;
END_VAR
    scans := scans + 1;
    alarm(condition := TRUE, delay := T#0s, ack := TRUE);
    ASSERT_EQUAL(E_AlarmState#ActiveUnacked, alarm.state, 'still unacknowledged');
END_FUNCTION_BLOCK
