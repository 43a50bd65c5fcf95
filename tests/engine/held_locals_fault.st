// Tests that the instance variables a POU body holds in Python locals (a speed-up of the
// compiler) are stored back when a fault ends the scan, that a user FB called in the
// body sees its own inputs, and that bits and elements written in the body persist.
// run: --cycles 4
// expect-fault: 40 division by zero
// expect: Main.n = 4
// expect: Main.flags = 15
// expect: Main.acc.total = 10
// expect: Main.hist = [1, 3, 6, 10]
// expect: Main.divisor = 0
FUNCTION_BLOCK Accumulate
VAR_INPUT
    add : INT;
END_VAR
VAR_OUTPUT
    total : INT;
END_VAR
    total := total + add;
END_FUNCTION_BLOCK

PROGRAM Main
VAR
    n : INT;
    flags : BYTE;
    acc : Accumulate;
    hist : ARRAY[1..4] OF INT;
    divisor : INT := 4;
    q : INT;
END_VAR
    n := n + 1;
    CASE n OF
        1: flags.0 := TRUE;
        2: flags.1 := TRUE;
        3: flags.2 := TRUE;
        4: flags.3 := TRUE;
    END_CASE
    acc(add := n);
    hist[n] := acc.total;
    divisor := divisor - 1;
    q := n / divisor;
    q := q + n;
END_PROGRAM
