"""The semantic checker: types every expression, resolves every name, validates every
statement, and reports what IEC 61131-3 (in its CODESYS/TwinCAT reading) rejects.

Its result, `CheckedProgram`, is the only thing the compiler accepts: the units, the
global scope, and side tables giving the type of each expression and the symbol each
name or member denotes (keyed by `id()` of the AST node; the program keeps the nodes alive).

One module per concern, each a mixin of `Checker` (joined in `core`): `declarations`,
`objects` (inheritance, interfaces, visibility), `configuration`, `statements`,
`assignments`, `names`, `expressions`, `calls`, `standard_calls`; `type_rules` and
`wording` hold the pure helpers they share, `context` and `results` their data.
This package only re-exports; it must not hold rules.
"""

from .context import Context
from .core import Checker, check
from .results import ActionRef, CheckedProgram, Conversion, ResultValue

__all__ = ["ActionRef", "CheckedProgram", "Checker", "Context", "Conversion", "ResultValue",
           "check"]
