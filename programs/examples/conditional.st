(* Conditional compilation (docs/language.md): the branch compiled depends on what the
   build defines.
       stplc run programs/examples/conditional.st --dump-json
       stplc run programs/examples/conditional.st -D SIMULATION --dump-json
       stplc run programs/examples/conditional.st -D LINE=2 --dump-json *)
PROGRAM Main
VAR
    speed : REAL;
    source : STRING;
END_VAR
{IF defined(SIMULATION)}
    speed := 12.5;
    source := 'simulated drive';
{ELSIF hasvalue(LINE, '2') AND NOT defined(OLD_DRIVE)}
    speed := 20.0;
    source := 'line 2 drive';
{ELSE}
    speed := 25.0;
    source := 'drive';
{END_IF}
END_PROGRAM
