// Tests W008: FOR loops whose constant end is the limit of the counter's type, so they never end
PROGRAM PRG_EndlessFor
VAR CONSTANT
    LAST_INDEX : INT := 32767;
END_VAR
VAR
    i     : INT;
    b     : BYTE;
    s     : SINT;
    wide  : DINT;
    hits  : DINT;
END_VAR
    FOR i := 32760 TO 32767 DO           // expect: W008
        hits := hits + 1;
    END_FOR
    FOR i := 0 TO LAST_INDEX BY 100 DO   // expect: W008
        hits := hits + 1;
    END_FOR
    FOR b := 0 TO 16#FF DO               // expect: W008
        hits := hits + 1;
    END_FOR
    FOR s := 10 TO -128 BY -1 DO         // expect: W008
        hits := hits + 1;
    END_FOR
    FOR i := 32760 TO 32766 DO
        hits := hits + 1;
    END_FOR
    FOR wide := 32760 TO 32767 DO
        hits := hits + 1;
    END_FOR
    FOR s := 10 TO -127 BY -1 DO
        hits := hits + 1;
    END_FOR
    FOR i := 0 TO 32767 BY -1 DO
        hits := hits + 1;
    END_FOR
END_PROGRAM
