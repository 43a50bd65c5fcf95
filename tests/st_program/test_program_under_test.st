(* A PROGRAM of the code under test, driven by ST unit tests: a test calls it with its
   inputs and reads its variables. It is one instance for every test of the run, as a
   PROGRAM is on the PLC, so each test sets what it relies on. *)
PROGRAM LevelControl
VAR_INPUT
    raw : INT;                   (* 0..32767 = 0..2 m *)
END_VAR
VAR
    level : REAL;                (* m *)
    pump : BOOL;
    filling : TON;
    scans : INT;
END_VAR
scans := scans + 1;
level := INT_TO_REAL(raw) * 2.0 / 32767.0;
filling(IN := level < 1.0, PT := T#2s);
pump := level < 1.0 AND NOT filling.Q;     (* stops after 2 s of filling: a pump guard *)
END_PROGRAM

{attribute 'test'}
PROGRAM TestProgramScalesItsInput
LevelControl(raw := 8192);
ASSERT_NEAR(0.5, LevelControl.level, 0.001, 'a quarter of the range: 0.5 m');
ASSERT_TRUE(LevelControl.pump, 'the pump runs below 1 m');
END_PROGRAM

{attribute 'test'}
{attribute 'test_cycles' := '30'}
{attribute 'test_period' := 'T#100ms'}
PROGRAM TestProgramGuardAtItsOwnPeriod
VAR
    scans : INT;
END_VAR
(* 100 ms scans: the 2 s guard ends the pumping on the 21st scan of this test (the
   program's timer ran in the test before, so it is reset first); at 10 ms scans the
   21st would be at 0.2 s, still pumping. *)
scans := scans + 1;
IF scans = 1 THEN
    LevelControl(raw := 32767);          (* above 1 m: the timer resets *)
END_IF
LevelControl(raw := 8192);
IF scans = 20 THEN
    ASSERT_TRUE(LevelControl.pump, 'still pumping after 1.9 s');
ELSIF scans = 21 THEN
    ASSERT_FALSE(LevelControl.pump, 'stopped after 2 s');
    TEST_FINISHED();
END_IF
END_PROGRAM
