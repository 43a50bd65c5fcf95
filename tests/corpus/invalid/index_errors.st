// Tests E029: indexing a non-array, wrong number of indices, constant index out of bounds
// (of an array, or of a STRING, indexed 0..its length), a string indexed by a REAL
PROGRAM PRG_Indexes
VAR
    i    : INT;
    arr  : ARRAY[1..10] OF INT;
    grid : ARRAY[1..3, 1..4] OF REAL;
    x    : REAL;
    name : STRING(8);
    code : BYTE;
END_VAR
    i[1] := 5;                  // expect: E029
    x := grid[2];               // expect: E029
    x := grid[1, 2, 3];         // expect: E029
    arr[11] := 0;               // expect: E029
    code := name[9];            // expect: E029
    code := name[x];            // expect: E029
    code := name[8];
    i := arr[0];                // expect: E029
    // valid accesses
    arr[i] := 1;
    arr[10] := arr[1];
    grid[3, 4] := x;
END_PROGRAM
