"""Parse ST text into a `CompilationUnit`, or into located diagnostics.

The lark LALR parser runs with the AST builder as its inline transformer, so no parse tree
is ever built (that is what makes parsing fast enough for 20k+ lines/s). Malformed input of
every kind (syntax errors, unterminated comments or strings, bad literals, empty files)
ends as an E00x diagnostic, never as an exception. Conditional pragmas (`{IF defined(X)}`)
are resolved on the text first, by `conditional`, so inactive code is never lexed.

This module holds the entry points and the lark parser they share; the builder's
callbacks are in `build_declarations`, `build_statements` and `build_expressions`, the
driver in `lalr`, the wording of syntax errors in `syntax_errors`, pragmas in `pragmas`.
"""

from __future__ import annotations

from dataclasses import replace
from functools import lru_cache
from importlib import resources

import lark
from lark import Token, Transformer
from lark.exceptions import UnexpectedToken

from ..diagnostics import Diagnostic, error
from ..source import SourceError, SourceFile, Span, read_source
from . import ast as A
from . import conditional, twincat
from .build_declarations import DeclarationBuilder
from .build_expressions import ExpressionBuilder
from .build_statements import StatementBuilder
from .lalr import drive
from .lexer import StLexer
from .parse_state import BuildError, Collector, collectors, span_of, token_span
from .pragmas import message_pragmas
from .syntax_errors import lexical_diagnostics, syntax_diagnostic


def _on_pragma(tok: Token) -> Token:
    collectors[-1].pragmas.append(tok)
    return tok


def _on_bad_comment(tok: Token) -> Token:
    collectors[-1].lexical_errors.append(("E002", tok))
    return tok


def _on_bad_string(tok: Token) -> Token:
    collectors[-1].lexical_errors.append(("E003", tok))
    return tok


_ERROR_TERMINALS = r"""
// Fallbacks, tried only where the real comment/string terminals fail to match.
UNTERMINATED_COMMENT.2: /\(\*[\s\S]*/
UNTERMINATED_STRING.1: /'[^\n]*|"[^\n]*/
%ignore UNTERMINATED_COMMENT
%ignore UNTERMINATED_STRING
"""


class AstBuilder(DeclarationBuilder, StatementBuilder, ExpressionBuilder, Transformer):
    """Lark callbacks, one per grammar rule or alias, that build AST nodes directly."""


@lru_cache(maxsize=1)
def _parser() -> lark.Lark:
    grammar = resources.files(__package__).joinpath("st.lark").read_text(encoding="utf-8")
    return lark.Lark(
        grammar + _ERROR_TERMINALS,
        parser="lalr",
        lexer=StLexer,
        maybe_placeholders=True,
        transformer=AstBuilder(),
        lexer_callbacks={"PRAGMA": _on_pragma, "UNTERMINATED_COMMENT": _on_bad_comment,
                         "UNTERMINATED_STRING": _on_bad_string},
        cache=True,
    )


def parse_text(text: str, path: str = "<string>", defines: conditional.Defines | None = None
               ) -> tuple[A.CompilationUnit | None, list[Diagnostic]]:
    """Parse ST source text. Returns the unit (None on a syntax error) and diagnostics.
    `defines` are the compiler definitions its `{IF defined(...)}` pragmas see."""
    text, directive_errors = conditional.resolve(text, path, defines)
    if directive_errors:
        return None, directive_errors
    parser = _parser()
    collector = Collector(path, text)
    collectors.append(collector)
    diags: list[Diagnostic] = []
    try:
        syntax: list[UnexpectedToken] = []
        try:
            items = drive(parser, text, syntax)
        except BuildError as b:
            span = b.where if isinstance(b.where, Span) else token_span(b.where)
            items = None
            diags.append(error(b.code, span, b.message))
        lexical = lexical_diagnostics(collector, path)
        if lexical:
            # What follows an unterminated comment or string is rarely worth reporting.
            first = lexical[0].span.line
            diags = [d for d in diags if d.span.line < first]
            syntax = [e for e in syntax if e.token.line is not None and e.token.line < first]
        diags = [syntax_diagnostic(e, path, text, parser) for e in syntax] + diags + lexical
        diags += [error("E007", span_of(where), f"invalid literal: {message}")
                  for where, message in collector.literal_errors]
        if items is None or diags:
            return None, sorted(diags, key=lambda d: (d.span.line, d.span.column))
        if not items:
            return None, [error("E006", Span(path, 1, 1, 1, 1),
                                "the file holds no declarations (no PROGRAM, FUNCTION, "
                                "FUNCTION_BLOCK, TYPE, VAR_GLOBAL or CONFIGURATION)")]
        return A.CompilationUnit(path, tuple(items), tuple(collector.direct_addresses.values()),
                                 message_pragmas(collector.pragmas),
                                 span=Span(path, 1, 1, 1, 1)), []
    finally:
        collectors.pop()


def parse_source(source: SourceFile, defines: conditional.Defines | None = None
                 ) -> tuple[A.CompilationUnit | None, list[Diagnostic]]:
    """Parse an already read source file: ST text, or a TwinCAT object file (`.TcPOU`,
    ...), whose ST is laid out where it stands in the XML (`twincat.render`)."""
    if not twincat.is_twincat(source.path):
        return parse_text(source.text, source.path, defines)
    rendered = twincat.render(source.text, source.path)
    if rendered.diagnostics:
        return None, rendered.diagnostics
    unit, diags = parse_text(rendered.text, source.path, defines)
    if unit is None or not rendered.gvl_names:
        return unit, diags
    name = rendered.gvl_names[0]        # one global variable list per .TcGVL file
    items = tuple(replace(item, namespace=name) if isinstance(item, A.GlobalVarDecl) else item
                  for item in unit.items)
    return replace(unit, items=items), diags


def parse_file(path: str, defines: conditional.Defines | None = None
               ) -> tuple[SourceFile | None, A.CompilationUnit | None, list[Diagnostic]]:
    """Read and parse a file; every failure comes back as a diagnostic."""
    try:
        source = read_source(path)
    except SourceError as exc:
        return None, None, [error(exc.code, exc.span, exc.message)]
    unit, diags = parse_source(source, defines)
    return source, unit, diags
