// Shifts and rotations with a signed operand beside a bit string of the same width in
// one program (each keeps its own rule: SHR of an INT is arithmetic, of a WORD logical),
// and negative counts, read as their bits are, unsigned: beyond the width.
// expect: Main.word_shr = 60
// expect: Main.int_shr = -4
// expect: Main.word_shl_negative = 0
// expect: Main.word_shr_negative = 0
// expect: Main.int_shr_negative = -1
// expect: Main.word_ror_negative = 480
// expect: Main.word_rol_negative = 120
PROGRAM Main
VAR
    w : WORD := 16#00F0;           (* 240 *)
    i : INT := -16;
    minusOne : INT := -1;
    word_shr : WORD;
    int_shr : INT;
    word_shl_negative : WORD;
    word_shr_negative : WORD;
    int_shr_negative : INT;
    word_ror_negative : WORD;
    word_rol_negative : WORD;
END_VAR
    word_shr := SHR(w, 2);                      (* 240 / 4 *)
    int_shr := SHR(i, 2);                       (* -16 / 4, the sign kept *)
    word_shl_negative := SHL(w, minusOne);      (* 16#FFFF places: all out *)
    word_shr_negative := SHR(w, minusOne);
    int_shr_negative := SHR(i, minusOne);       (* the sign fills every bit *)
    word_ror_negative := ROR(w, minusOne);      (* -1 MOD 16 = 15: ROL by 1 = 480 *)
    word_rol_negative := ROL(w, minusOne);      (* ROL by 15 = ROR by 1 = 120 *)
END_PROGRAM
