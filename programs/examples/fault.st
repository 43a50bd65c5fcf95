(* A run-time fault (docs/running.md): the third scan divides by zero.
       stplc run programs/examples/fault.st --cycles 5 --dump-json *)
PROGRAM Main
VAR
    scans : INT;
    divisor : INT := 3;
    quotient : INT;
END_VAR
scans := scans + 1;
divisor := divisor - 1;
quotient := 100 / divisor;
END_PROGRAM
