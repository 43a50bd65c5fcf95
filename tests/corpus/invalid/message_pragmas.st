// Tests the message pragmas of compiled code: {warning} is W007 and {error} E017 with
// their text, as CODESYS reports them; {info} and {text} are not shown, and an {error}
// in a branch that is not compiled is not either
{warning 'W01: the gains are the paper simulation values'}      // expect: W007
PROGRAM Main
VAR
    cycles : UDINT; {info 'TODO: a better name'}
END_VAR
{IF defined(MACHINE)}
    {error 'this program is for the simulation only'}
{ELSE}
    cycles := cycles + 1;
{END_IF}
    {error 'unfinished'}                                         // expect: E017
    {text 'Main compiled'}
END_PROGRAM
