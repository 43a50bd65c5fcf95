(*
    signals.st
    The field signals: 4..20 mA inputs with NAMUR NE 43 supervision, a stuck-signal
    detector, and the 4..20 mA output.
*)

(* ======================================================================================
   FB_Transmitter420: counts of a 4..20 mA input -> loop current and engineering value.
   The card reads 4 mA as 0 and 20 mA as RAW_AT_20MA counts, linearly on both sides (an
   open loop, 0 mA, reads -6912). Below CURRENT_FAIL_LOW (wire break, a transmitter
   signalling a failure) or above CURRENT_FAIL_HIGH (short circuit, failure) the reading
   is invalid: `value` holds the last valid one, and `fault` follows after `faultDelay`.
   ====================================================================================== *)
FUNCTION_BLOCK FB_Transmitter420
VAR_INPUT
    raw        : INT;             (* counts from the card *)
    engMin     : REAL;            (* engineering value at 4 mA *)
    engMax     : REAL;            (* engineering value at 20 mA *)
    faultDelay : TIME := SIGNAL_FAULT_DELAY;
END_VAR
VAR_OUTPUT
    current    : REAL;            (* mA *)
    value      : REAL;            (* engineering value; the last valid one while invalid *)
    invalid    : BOOL;            (* the current is outside the NE 43 band now *)
    wireBreak  : BOOL;            (* below CURRENT_FAIL_LOW now *)
    fault      : BOOL;            (* invalid for faultDelay *)
END_VAR
VAR
    faultTimer : TON;
END_VAR
    current := 4.0 + INT_TO_REAL(raw) * 16.0 / INT_TO_REAL(RAW_AT_20MA);
    wireBreak := current < CURRENT_FAIL_LOW;
    invalid := wireBreak OR current > CURRENT_FAIL_HIGH;
    IF NOT invalid THEN
        (* 3.6..4 mA and 20..21 mA are a transmitter's saturation, read on the line. *)
        value := engMin + (current - 4.0) / 16.0 * (engMax - engMin);
    END_IF
    faultTimer(IN := invalid, PT := faultDelay);
    fault := faultTimer.Q;
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_StuckDetector: a signal whose counts do not change for `stuckTime` is stuck (a
   frozen transmitter, a card holding its last value). A live measurement is never still
   to the count: the transmitter's noise alone moves it by several counts every sample.
   ====================================================================================== *)
FUNCTION_BLOCK FB_StuckDetector
VAR_INPUT
    raw       : INT;              (* counts *)
    stuckTime : TIME := LEVEL_STUCK_TIME;
END_VAR
VAR_OUTPUT
    stuck     : BOOL;             (* unchanged for stuckTime *)
END_VAR
VAR
    rawPrev   : INT;
    started   : BOOL;
    still     : TON;
END_VAR
    still(IN := started AND raw = rawPrev, PT := stuckTime);
    stuck := still.Q;
    rawPrev := raw;
    started := TRUE;
END_FUNCTION_BLOCK


(* ======================================================================================
   FB_AnalogOut420: an engineering value -> counts of a 4..20 mA output (0..RAW_AT_20MA),
   clamped to the range first, so REAL_TO_INT (round to nearest) cannot overflow.
   ====================================================================================== *)
FUNCTION_BLOCK FB_AnalogOut420
VAR_INPUT
    value  : REAL;                (* engineering value *)
    engMin : REAL;                (* at 4 mA *)
    engMax : REAL;                (* at 20 mA *)
END_VAR
VAR_OUTPUT
    raw    : INT;                 (* counts for the card *)
END_VAR
    IF engMax <= engMin THEN
        raw := 0;
    ELSE
        raw := REAL_TO_INT((LIMIT(engMin, value, engMax) - engMin) / (engMax - engMin)
                           * INT_TO_REAL(RAW_AT_20MA));
    END_IF
END_FUNCTION_BLOCK
