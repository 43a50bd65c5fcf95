(*
    signals.st
    Winder: the general signal blocks (no machine knowledge, no globals).

    FB_AnalogIn      A/D counts -> engineering value, with the card's supervision
    FB_AnalogOut     engineering value -> D/A counts
    FB_RateLimiter   a ramp towards a target at a limited rate
    FB_LowPass       first-order low-pass filter
    FB_EncoderSpeed  a wrapping encoder counter -> shaft speed
    FB_AlarmWord     alarms that stay until their cause is gone and they are acknowledged
*)

(* The scaling of one analog channel: counts at the ends of the engineering range. *)
TYPE ST_AnalogScaling :
STRUCT
    nRawMin      : INT := 0;        (* counts at fEngMin (0 or 4 mA) *)
    nRawMax      : INT := 32767;    (* counts at fEngMax (20 mA, or 10 V) *)
    fEngMin      : REAL := 0.0;     (* engineering value at nRawMin *)
    fEngMax      : REAL := 100.0;   (* engineering value at nRawMax *)
    nRawOverflow : INT := 32767;    (* the code the card gives when saturated *)
END_STRUCT
END_TYPE

(* Card status word bits, as Beckhoff EL3xxx analog input terminals report them. *)
VAR_GLOBAL CONSTANT
    CARD_STATUS_UNDERRANGE : WORD := 16#0001;   (* bit 0: below the measuring range *)
    CARD_STATUS_OVERRANGE  : WORD := 16#0002;   (* bit 1: above the measuring range *)
    CARD_STATUS_ERROR      : WORD := 16#0040;   (* bit 6: wire break, channel failed *)
END_VAR


(* ======================================================================================
   FB_AnalogIn: A/D counts -> engineering value, clamped, with signal supervision.
   fault is TRUE for a reading below the live zero by more than faultMargin (a lost loop
   current), for the card's overflow code, for a bad scaling, and for any of the status
   bits above (0 from a card without a status word).
   ====================================================================================== *)
FUNCTION_BLOCK FB_AnalogIn
VAR_INPUT
    raw         : INT;            (* counts from the A/D converter *)
    engMin      : REAL;           (* engineering value at rawMin, caller's unit *)
    engMax      : REAL;           (* engineering value at rawMax, caller's unit *)
    rawMin      : INT := 0;       (* counts at the bottom of the range (4 mA) *)
    rawMax      : INT := 32767;   (* counts at the top of the range *)
    faultMargin : INT := 328;     (* counts (about 1 % of span) allowed below rawMin *)
    rawOverflow : INT := 32767;   (* the card's saturation code (Siemens format: 32767
                                     above the overrange region) *)
    status      : WORD;           (* the card's status word, 0 if it has none *)
END_VAR
VAR_OUTPUT
    value       : REAL;           (* engineering value, clamped to engMin..engMax *)
    fault       : BOOL;           (* wire break, over-range, card error or bad scaling *)
END_VAR
VAR_TEMP
    rawClamped  : INT;            (* counts, raw limited to rawMin..rawMax *)
END_VAR
    IF rawMax <= rawMin THEN
        value := engMin;
        fault := TRUE;
    ELSE
        rawClamped := LIMIT(rawMin, raw, rawMax);
        value := engMin + DINT_TO_REAL(rawClamped - rawMin) * (engMax - engMin)
                 / DINT_TO_REAL(rawMax - rawMin);
        fault := raw < rawMin - faultMargin OR raw >= rawOverflow
                 OR (status AND (CARD_STATUS_UNDERRANGE OR CARD_STATUS_OVERRANGE
                                 OR CARD_STATUS_ERROR)) <> 0;
    END_IF
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_AnalogOut: engineering value -> D/A counts, clamped to the output range.
   ====================================================================================== *)
FUNCTION_BLOCK FB_AnalogOut
VAR_INPUT
    value   : REAL;           (* engineering value, caller's unit *)
    engMin  : REAL;           (* engineering value at rawMin *)
    engMax  : REAL;           (* engineering value at rawMax *)
    rawMin  : INT := 0;       (* counts at the bottom of the range *)
    rawMax  : INT := 32767;   (* counts at the top of the range *)
END_VAR
VAR_OUTPUT
    raw     : INT;            (* counts for the D/A converter *)
END_VAR
VAR_TEMP
    clamped : REAL;           (* value limited to engMin..engMax *)
END_VAR
    IF engMax <= engMin THEN
        raw := rawMin;
    ELSE
        (* Clamped first, so REAL_TO_INT cannot overflow; a NaN fails the comparison
           and is written as the bottom of the range. *)
        IF value >= engMin THEN
            clamped := MIN(value, engMax);
        ELSE
            clamped := engMin;
        END_IF
        raw := rawMin + REAL_TO_INT((clamped - engMin) / (engMax - engMin)
                                    * DINT_TO_REAL(rawMax - rawMin));
    END_IF
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_RateLimiter: moves its output towards a target at a limited rate.
   ====================================================================================== *)
FUNCTION_BLOCK FB_RateLimiter
VAR_INPUT
    target     : REAL;        (* value to move towards, caller's unit *)
    rate       : REAL;        (* maximum rate of change, caller's unit per s, >= 0 *)
    sampleTime : TIME;        (* period of the task that calls this block *)
    track      : BOOL;        (* TRUE: output follows trackValue at once (initialise) *)
    trackValue : REAL;        (* value to follow while track is TRUE, caller's unit *)
END_VAR
VAR_OUTPUT
    out        : REAL;        (* rate-limited value, caller's unit *)
END_VAR
VAR_TEMP
    maxStep    : REAL;        (* largest change allowed in this call, caller's unit *)
END_VAR
    IF track THEN
        out := trackValue;
    ELSE
        (* A negative rate would invert the LIMIT bounds; treat it as "hold". *)
        maxStep := MAX(rate, 0.0) * MAX(TIME_TO_REAL(sampleTime) / 1000.0, 0.0);
        out := LIMIT(out - maxStep, target, out + maxStep);
    END_IF
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_LowPass: y += Ts / (T + Ts) * (u - y), the backward-Euler first-order lag of time
   constant filterTime. reset sets y to u.
   ====================================================================================== *)
FUNCTION_BLOCK FB_LowPass
VAR_INPUT
    u          : REAL;        (* input, caller's unit *)
    filterTime : REAL;        (* s, time constant; 0 passes u through *)
    sampleTime : TIME;        (* period of the calling task *)
    reset      : BOOL;        (* TRUE: y := u *)
END_VAR
VAR_OUTPUT
    y          : REAL;        (* filtered value, caller's unit *)
END_VAR
VAR_TEMP
    ts         : REAL;        (* s *)
END_VAR
    ts := TIME_TO_REAL(sampleTime) / 1000.0;
    IF reset OR NOT (filterTime > 0.0) THEN
        y := u;
    ELSE
        y := y + ts / (filterTime + ts) * (u - y);
    END_IF
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_EncoderSpeed: the speed of a shaft from a 16-bit encoder counter that wraps. The
   count difference over one call is taken modulo 65536 into -32768..32767, so the
   counter may wrap any number of times as long as it moves less than half its range per
   call. The speed is filtered by filterTime.
   ====================================================================================== *)
FUNCTION_BLOCK FB_EncoderSpeed
VAR_INPUT
    count         : UINT;     (* the counter card's value *)
    countsPerRev  : REAL;     (* counts per revolution (edges, after quadrature) *)
    sampleTime    : TIME;     (* period of the calling task *)
    filterTime    : REAL;     (* s, time constant of the speed filter *)
END_VAR
VAR_OUTPUT
    speed         : REAL;     (* rad/s, filtered; positive counting up *)
END_VAR
VAR
    countLast     : UINT;     (* the count of the previous call *)
    started       : BOOL;     (* a previous count exists *)
    filter        : FB_LowPass;
END_VAR
VAR_TEMP
    delta         : DINT;     (* counts moved since the previous call *)
    ts            : REAL;     (* s *)
    rawSpeed      : REAL;     (* rad/s, unfiltered *)
END_VAR
    ts := TIME_TO_REAL(sampleTime) / 1000.0;
    IF started AND ts > 0.0 AND countsPerRev > 0.0 THEN
        delta := UINT_TO_DINT(count) - UINT_TO_DINT(countLast);
        IF delta > 32767 THEN
            delta := delta - 65536;
        ELSIF delta < -32768 THEN
            delta := delta + 65536;
        END_IF
        rawSpeed := DINT_TO_REAL(delta) / countsPerRev * 6.2831853 / ts;
        filter(u := rawSpeed, filterTime := filterTime, sampleTime := sampleTime);
        speed := filter.y;
    END_IF
    countLast := count;
    started := TRUE;
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_AlarmWord: up to 32 alarms in the ISA-18.2 sense, one bit each. An alarm rises
   with its cause and stays until the cause is gone and the operator has acknowledged
   it (ack TRUE in any call after it rose; an acknowledgement given while the cause is
   still there counts once it has gone); a cause that rises again needs a new one.
   ====================================================================================== *)
FUNCTION_BLOCK FB_AlarmWord
VAR_INPUT
    causes  : DWORD;          (* the alarm conditions now, one bit each *)
    ack     : BOOL;           (* the operator acknowledges all alarms *)
END_VAR
VAR_OUTPUT
    alarms  : DWORD;          (* raised and not yet cleared *)
    acked   : DWORD;          (* acknowledged since they rose *)
END_VAR
    acked := acked AND NOT (causes AND NOT alarms);
    alarms := alarms OR causes;
    IF ack THEN
        acked := acked OR alarms;
    END_IF
    alarms := alarms AND NOT (acked AND NOT causes);
    acked := acked AND alarms;
END_FUNCTION_BLOCK
