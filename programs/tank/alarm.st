(*
    alarm.st
    FB_Alarm: one alarm of the alarm list, latched until acknowledged (ISA-18.2 states):

        Normal --condition for `delay`--> ActiveUnacked --ack--> ActiveAcked
        ActiveUnacked --condition gone--> ClearedUnacked --ack--> Normal
        ActiveAcked --condition gone--> Normal
        ClearedUnacked --condition again--> ActiveUnacked

    `latched` (active or not acknowledged) is what the list shows and what a trip holds
    on: a trip stands until its cause has gone and the operator has acknowledged it. An
    acknowledgement is the rising edge of `ack`, taken before a new activation in the
    same scan, so a press can only acknowledge what was already there.
*)
FUNCTION_BLOCK FB_Alarm
VAR_INPUT
    condition : BOOL;             (* the abnormal condition *)
    delay     : TIME;             (* it must stand this long (on-delay) *)
    ack       : BOOL;             (* the operator's acknowledge: a rising edge *)
END_VAR
VAR_OUTPUT
    active    : BOOL;             (* the condition, after the delay *)
    unacked   : BOOL;             (* not acknowledged since it last became active *)
    latched   : BOOL;             (* active OR unacked: on the alarm list *)
    state     : E_AlarmState;
    count     : UDINT;            (* how often it became active *)
END_VAR
VAR
    onDelay   : TON;
    ackEdge   : R_TRIG;
    wasActive : BOOL;
END_VAR
    onDelay(IN := condition, PT := delay);
    ackEdge(CLK := ack);
    IF ackEdge.Q THEN
        unacked := FALSE;
    END_IF
    active := onDelay.Q;
    IF active AND NOT wasActive THEN
        unacked := TRUE;
        count := count + 1;
    END_IF
    wasActive := active;
    latched := active OR unacked;
    IF active AND unacked THEN
        state := E_AlarmState#ActiveUnacked;
    ELSIF active THEN
        state := E_AlarmState#ActiveAcked;
    ELSIF unacked THEN
        state := E_AlarmState#ClearedUnacked;
    ELSE
        state := E_AlarmState#Normal;
    END_IF
END_FUNCTION_BLOCK
