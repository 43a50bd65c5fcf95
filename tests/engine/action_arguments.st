// Tests actions called with arguments, as TwinCAT allows: the block's inputs are set,
// the action runs, its outputs are read (an action called without them keeps the last
// inputs).
// run: --cycles 2
// expect: Main.n = 3
// expect: Main.text = "a:add"
// expect: Main.log.count = 4
// expect: Main.log.enabled = false
FUNCTION_BLOCK FB_Log
VAR_INPUT
    prefix : STRING;
    enabled : BOOL;
END_VAR
VAR_OUTPUT
    count : INT;
    last : STRING;
END_VAR
ACTION Clear:
    count := 0;
    last := prefix;
END_ACTION
ACTION Add:
    IF enabled THEN
        count := count + 1;
        last := CONCAT(prefix, 'add');
    END_IF
END_ACTION
END_FUNCTION_BLOCK
PROGRAM Main
VAR
    log : FB_Log;
    n : INT;
    text : STRING;
END_VAR
    log.Add(prefix := 'a:', enabled := TRUE, count => n);
    log.Add();
    log.Add(enabled := FALSE, last => text);
END_PROGRAM
