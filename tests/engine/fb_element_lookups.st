// Tests reads of an FB array element's outputs after its call, which the compiler may
// take from the instance it looked up for the call: a replaced element and a call in a
// branch that did not run must be seen, in straight code and in a FOR loop.
// expect: Main.sameElement = 1
// expect: Main.afterReplace = 7
// expect: Main.afterSkippedCall = 3
// expect: Main.loopSum = 42
// expect: Main.loopReplaced = 21
FUNCTION_BLOCK Box
VAR_INPUT
    inValue : INT;
END_VAR
VAR_OUTPUT
    outValue : INT;
END_VAR
    outValue := inValue;
END_FUNCTION_BLOCK

PROGRAM Main
VAR
    boxes : ARRAY[1..3] OF Box;
    spare : Box;
    k : INT;
    sameElement, afterReplace, afterSkippedCall, loopSum, loopReplaced : INT;
    flag : BOOL;
END_VAR
    boxes[3](inValue := 3);
    boxes[1](inValue := 1);
    sameElement := boxes[1].outValue;
    spare(inValue := 7);
    boxes[2](inValue := 5);
    boxes[2] := spare;
    afterReplace := boxes[2].outValue;
    IF flag THEN
        boxes[3](inValue := 99);
    END_IF
    afterSkippedCall := boxes[3].outValue;
    loopSum := 0;
    loopReplaced := 0;
    FOR k := 1 TO 3 DO
        boxes[k](inValue := k * 7);
        loopSum := loopSum + boxes[k].outValue;
        IF k = 3 THEN
            boxes[k] := spare;
            loopReplaced := loopReplaced + boxes[k].outValue;
        ELSIF k = 2 THEN
            loopReplaced := loopReplaced + boxes[k].outValue;
        END_IF
    END_FOR
END_PROGRAM
