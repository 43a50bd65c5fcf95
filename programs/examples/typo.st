(* A mistake for `stplc check` to find (README.md, docs/diagnostics.md). *)
PROGRAM Main
VAR
    count : INT;
    limitReached : BOOL;
END_VAR
count := cuont + 1;
limitReached := count >= 10;
END_PROGRAM
