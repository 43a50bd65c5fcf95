// Tests that an FB called by a program sees the program's variables as they are at the
// call when it reads them by the program's name (the compiler may hold a program's
// variables in Python locals only when nothing can read them meanwhile).
// run: --cycles 3
// expect: Counter.n = 3
// expect: Counter.seen = 3
// expect: Counter.reader.value = 3
FUNCTION_BLOCK Reader
VAR_OUTPUT
    value : INT;
END_VAR
    value := Counter.n;
END_FUNCTION_BLOCK

PROGRAM Counter
VAR
    n : INT;
    seen : INT;
    reader : Reader;
END_VAR
    n := n + 1;
    reader();
    seen := reader.value;
    n := n + 0;
END_PROGRAM
