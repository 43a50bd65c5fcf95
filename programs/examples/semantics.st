(* Results that IEC leaves to the implementation, as stplc computes them (docs/semantics.md):
       stplc run programs/examples/semantics.st --dump-json *)
TYPE U_Word :
UNION
    w : WORD;
    b : ARRAY[0..1] OF BYTE;
END_UNION
END_TYPE

PROGRAM Main
VAR
    i : INT := 100;
    u : USINT := 1;
    a : INT := 32767;
    b : INT := -32768;
    r : REAL := 1.0;
    x : REAL := 0.1;
    scaled : INT;          (* i * 1000 / 1000: 32-bit intermediates, no wrap *)
    negHalf : INT;         (* -u / 2 with USINT u = 1: promoted as a signed value *)
    wrapped : INT;         (* 32767 + 1 stored into an INT wraps *)
    quotient : INT;        (* -7 / 2 truncates toward zero *)
    remainder : INT;       (* -7 MOD 2 takes the dividend's sign *)
    stalled : BOOL;        (* r + 1.0E-8 stored into a REAL is r again *)
    lastBits : REAL;       (* x * 3.0 - 0.3: each operation rounded to single precision *)
    roundUp : INT;         (* REAL_TO_INT(2.5): halves away from zero *)
    roundDown : INT;       (* REAL_TO_INT(-2.5) *)
    truncated : DINT;      (* TRUNC(-2.7) *)
    ms : DINT;             (* TIME_TO_DINT(T#1s) *)
    wide : REAL;           (* DINT_TO_REAL(a - b): the INT difference widened to DINT *)
    narrow : REAL;         (* INT_TO_REAL(a - b): the difference wrapped to an INT *)
    days : TIME;           (* D#2024-01-02 - D#2024-01-01 *)
    bcd : INT;             (* WORD_BCD_TO_INT(16#1234) *)
    notBcd : INT;          (* WORD_BCD_TO_INT(16#12A4): a nibble above 9 *)
    uw : U_Word;           (* uw.w := 16#1234: little-endian bytes *)
END_VAR
VAR_TEMP
    s : REAL;
END_VAR
scaled := i * 1000 / 1000;
negHalf := -u / 2;
wrapped := a + 1;
quotient := -7 / 2;
remainder := -7 MOD 2;
s := r + 1.0E-8;
stalled := s = r;
lastBits := x * 3.0 - 0.3;
roundUp := REAL_TO_INT(2.5);
roundDown := REAL_TO_INT(-2.5);
truncated := TRUNC(-2.7);
ms := TIME_TO_DINT(T#1s);
wide := DINT_TO_REAL(a - b);
narrow := INT_TO_REAL(a - b);
days := D#2024-01-02 - D#2024-01-01;
bcd := WORD_BCD_TO_INT(16#1234);
notBcd := WORD_BCD_TO_INT(16#12A4);
uw.w := 16#1234;
END_PROGRAM
