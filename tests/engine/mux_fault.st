(* MUX selects the K-th input counting from 0, and the last one for a K beyond it (the
   CODESYS and TwinCAT help: "If K is greater than the number of other inputs, the last
   value is passed on"); a negative K, which they leave undefined, is a fault. Only the
   selected input is computed: the division by zero in IN0 is never evaluated. *)
PROGRAM Main
VAR
    k : INT := 1;
    z : INT;
    v : INT;
    w : INT;
    scans : INT;
END_VAR
scans := scans + 1;
v := MUX(k, 10, 20, 30);
w := MUX(k, 10 / z, 20, 30);
IF scans = 1 THEN
    k := 7;
ELSE
    k := -1;
END_IF
END_PROGRAM
// run: --cycles 4
// expect-fault: 14 MUX selector -1 is negative
// expect: Main.v = 30
// expect: Main.w = 30
// expect: Main.k = -1
// expect: Main.scans = 3
