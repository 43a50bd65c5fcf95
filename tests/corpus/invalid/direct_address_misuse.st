// Tests direct addresses in statements: a wildcard or a malformed address is E051, the
// address's type is its size's bit string (E020 where that does not fit), and one used
// at bits that a located global also covers overlaps it (W006)
VAR_GLOBAL
    gLamp AT %QX1.0 : BOOL;
END_VAR

PROGRAM Main
VAR
    level : INT;
    flag : BOOL;
    big : LWORD;
END_VAR
    flag := %IX0.3;
    %QW4 := 16#00FF;
    big := %IL8;
    level := WORD_TO_INT(%IW2);
    flag := %I*;                  // expect: E051
    flag := %IX0.9;               // expect: E051
    level := %IW2.1;              // expect: E051
    flag := %IW2;                 // expect: E020
    %QB1 := 16#0F;                // expect: W006
    gLamp := flag;
END_PROGRAM
