"""Conditional compilation: the CODESYS/TwinCAT pragmas `{IF}`, `{ELSIF}`, `{ELSE}`,
`{END_IF}`, `{define}` and `{undefine}`, resolved on the text before it is lexed.

The result is the text with every directive and every inactive branch replaced by spaces
(newlines kept), so the lexer never sees inactive code and every position of the active
code stays where it was. Conditions are `defined(NAME)`, `hasvalue(NAME, 'value')`,
`project_defined(NAME)` (defined by the project or the command line, not by `{define}`),
TRUE, FALSE, integers (non-zero is true), NOT, AND, OR and parentheses. The operators
that ask about the checked program (`defined(variable: x)`, `hastype`, ...) cannot be
answered before the program is parsed and are reported as unsupported. Every mistake is
an E008 diagnostic at the place it was made.
"""

from __future__ import annotations

import re
from bisect import bisect_right
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Optional

from ..diagnostics import Diagnostic, error
from ..source import Span
from .lexer import COMMENT_PATTERN

# The compiler definitions a build is given: upper-cased name -> value (None without one).
Defines = Mapping[str, Optional[str]]

DIRECTIVES = ("IF", "ELSIF", "ELSE", "END_IF", "DEFINE", "UNDEFINE")
_HINT = re.compile(r"\{\s*(?:IF|ELSIF|ELSE|END_IF|define|undefine)\b", re.IGNORECASE)
# What the scan stops at: the starts of comments, strings and pragmas.
_INTERESTING = re.compile(r"\(\*|//|['\"{]")
_LINE_END = re.compile(r"[^\n]*")
_STRINGS = {"'": re.compile(r"'(?:\$.|[^'$\n])*'"), '"': re.compile(r'"(?:\$.|[^"$\n])*"')}
_COMMENT = re.compile(COMMENT_PATTERN)
_PRAGMA = re.compile(r"\{[^}]*\}")
_WORD = re.compile(r"\{\s*([A-Za-z_]+)")
_NOT_NEWLINE = re.compile(r"[^\n]+")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_TOKEN = re.compile(r"\s*(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<string>'[^']*')"
                    r"|(?P<number>[0-9]+)|(?P<punct>[(),:])|(?P<other>\S))")
_OPERATORS = ("defined", "hasvalue", "project_defined")
# CODESYS operators that need declarations, types or attributes of the checked program.
_PROGRAM_QUERIES = ("hasattribute", "hastype", "hasconstanttype", "hasconstantvalue")


def define_from_text(text: str) -> tuple[str, Optional[str]]:
    """`NAME` or `NAME=VALUE` (a `--define` option, an entry of `[project] defines`) as
    (upper-cased name, value or None); ValueError says what is wrong."""
    name, sep, value = text.partition("=")
    name = name.strip()
    if not _NAME.fullmatch(name):
        raise ValueError(f"'{text}' is not NAME or NAME=VALUE (a name is letters, digits "
                         "and '_', not starting with a digit)")
    if sep and not value:
        raise ValueError(f"'{text}' gives no value after '='")
    return name.upper(), value if sep else None


def has_directives(text: str) -> bool:
    """Whether `text` may hold a conditional-compilation pragma (a quick test on the raw
    text; comments and strings are not told apart)."""
    return "{" in text and _HINT.search(text) is not None


def resolve(text: str, path: str, defines: Optional[Defines] = None) -> tuple[str, list[Diagnostic]]:
    """The text to lex, with directives and inactive branches blanked out, and the E008
    diagnostics of malformed directives. `defines` are the names the build defines."""
    if not has_directives(text):
        return text, []
    return _Resolver(text, path, dict(defines or {})).run()


@dataclass
class _Branch:
    """One open `{IF}`: where it is, and which of its branches is being read."""

    start: int
    outer_active: bool
    taken: bool          # some branch of this IF was chosen (or none can be: outer inactive)
    active: bool
    else_at: Optional[int] = None


class _ConditionError(Exception):
    def __init__(self, token: tuple[str, str, int], message: str, *notes: str):
        super().__init__(message)
        self.token = token
        self.message = message
        self.notes = notes


class _Resolver:
    """One pass over one file's text (see `resolve`)."""

    def __init__(self, text: str, path: str, given: dict[str, Optional[str]]):
        self.text = text
        self.path = path
        self.given = given
        self.defines = dict(given)
        self.stack: list[_Branch] = []
        self.blank: list[tuple[int, int]] = []
        self.diags: list[Diagnostic] = []
        self.line_starts: Optional[list[int]] = None

    @property
    def active(self) -> bool:
        return not self.stack or self.stack[-1].active

    def run(self) -> tuple[str, list[Diagnostic]]:
        text = self.text
        pos, end = 0, len(text)
        inactive_from = None        # where the current inactive stretch began
        open_comment = None         # an unterminated '(*' that swallowed the rest
        while pos < end:
            m = _INTERESTING.search(text, pos)
            if m is None:
                break
            start, mark = m.start(), m.group()
            if mark == "(*":
                comment = _COMMENT.match(text, start)
                if comment is None:
                    open_comment = start
                    break
                pos = comment.end()
            elif mark == "//":
                pos = _LINE_END.match(text, start).end()
            elif mark in _STRINGS:
                literal = _STRINGS[mark].match(text, start)
                pos = (literal or _LINE_END.match(text, start)).end()
            else:
                pragma = _PRAGMA.match(text, start)
                if pragma is None:
                    pos = start + 1         # the lexer reports the lone '{'
                    continue
                pos = pragma.end()
                word = _WORD.match(text, start)
                if word is None or word.group(1).upper() not in DIRECTIVES:
                    continue
                was_active = self.active
                self.directive(word.group(1).upper(), start, word.end(), pos)
                if not was_active:
                    self.blank.append((inactive_from, start))
                self.blank.append((start, pos))
                inactive_from = None if self.active else pos
        if inactive_from is not None:
            self.blank.append((inactive_from, end))
        for branch in self.stack:
            notes = [f"an unterminated '(*' at line {self.where(open_comment).line} runs to "
                     "the end of the file"] if open_comment is not None else []
            self.report(branch.start, "{IF} is never closed: no {END_IF} before the end "
                        "of the file", *notes, whole=True)
        return self.blanked(), self.diags

    def directive(self, word: str, start: int, after_word: int, end: int) -> None:
        """Apply one directive pragma `text[start:end]` (`word` upper-cased)."""
        body = self.text[after_word:end - 1]
        if word in ("DEFINE", "UNDEFINE"):
            if self.active:
                self.define(body, after_word, word)
            return
        if word == "IF":
            if self.active:
                chosen = self.condition(body, start, after_word, "IF")
                self.stack.append(_Branch(start, True, chosen, chosen))
            else:
                self.stack.append(_Branch(start, False, True, False))
            return
        if not self.stack:
            self.report(start, f"{{{word}}} without {{IF}}", whole=True)
            return
        branch = self.stack[-1]
        if word in ("ELSE", "END_IF") and body.strip():
            extra = _tokens(body, after_word)[0]
            self.report(extra[2], f"{{{word}}} takes nothing after it",
                        "write a condition only after {IF} or {ELSIF}"
                        if word == "ELSE" else "only the {END_IF} itself closes the {IF}")
        if word == "END_IF":
            self.stack.pop()
        elif branch.else_at is not None:
            self.report(start, f"{{{word}}} after the {{ELSE}} of this {{IF}}",
                        f"the {{ELSE}} is at line {self.where(branch.else_at).line}",
                        whole=True)
            branch.active = False
        elif word == "ELSE":
            branch.else_at = start
            branch.active = not branch.taken
            branch.taken = True
        elif branch.outer_active and not branch.taken:
            branch.active = branch.taken = self.condition(body, start, after_word, "ELSIF")
        else:
            branch.active = False

    def condition(self, body: str, start: int, offset: int, word: str) -> bool:
        """The value of the condition of the `{IF}` or `{ELSIF}` at `start` whose text
        `body` begins at `offset` (False after an error)."""
        tokens = _tokens(body, offset)
        if not tokens:
            self.report(start, f"{{{word}}} needs a condition",
                        "for example {IF defined(SIMULATION)}", whole=True)
            return False
        parser = _Condition(tokens, offset + len(body), self.defines, self.given)
        try:
            value = parser.expression()
            parser.finish()
        except _ConditionError as exc:
            self.report(exc.token[2], exc.message, *exc.notes, length=len(exc.token[1]))
            return False
        return value

    def define(self, body: str, offset: int, word: str) -> None:
        """`{define NAME}`, `{define NAME 'value'}` or `{undefine NAME}`."""
        tokens = _tokens(body, offset)
        if not tokens or tokens[0][0] != "name":
            where = tokens[0][2] if tokens else offset
            self.report(where, f"{{{word.lower()}}} needs a name", "for example "
                        f"{{{word.lower()} SIMULATION}}",
                        length=len(tokens[0][1]) if tokens else 1)
            return
        name = tokens[0][1].upper()
        rest = tokens[1:]
        value = None
        if word == "DEFINE" and rest and rest[0][0] == "string":
            value, rest = rest[0][1][1:-1], rest[1:]
        if rest:
            expected = "nothing after the name" if word == "UNDEFINE" \
                else "a value in quotes after the name, or nothing"
            self.report(rest[0][2], f"unexpected {_shown(rest[0])} in {{{word.lower()}}}",
                        f"expected {expected}", length=len(rest[0][1]))
            return
        if word == "DEFINE":
            self.defines[name] = value
        else:
            self.defines.pop(name, None)

    def report(self, offset: int, message: str, *notes: str, whole: bool = False,
               length: int = 1) -> None:
        span = self.where(offset)
        span = Span(self.path, span.line, span.column, span.line, span.column + max(1, length))
        if whole:
            # The whole pragma, where it stays on one line.
            close = self.text.find("}", offset)
            if close != -1 and "\n" not in self.text[offset:close]:
                span = Span(self.path, span.line, span.column, span.line,
                            span.column + close + 1 - offset)
        self.diags.append(error("E008", span, message, *notes))

    def where(self, offset: int) -> Span:
        if self.line_starts is None:
            self.line_starts = [0] + [m.end() for m in re.finditer("\n", self.text)]
        line = bisect_right(self.line_starts, offset)
        column = offset - self.line_starts[line - 1] + 1
        return Span(self.path, line, column, line, column + 1)

    def blanked(self) -> str:
        text = self.text
        out, pos = [], 0
        for start, stop in self.blank:
            out.append(text[pos:start])
            out.append(_NOT_NEWLINE.sub(lambda m: " " * len(m.group()), text[start:stop]))
            pos = stop
        out.append(text[pos:])
        return "".join(out)


def _shown(token: tuple[str, str, int]) -> str:
    """A token as a message quotes it."""
    if token[0] == "end":
        return "the end of the pragma"
    return token[1] if token[0] == "string" else f"'{token[1]}'"


def _tokens(body: str, offset: int) -> list[tuple[str, str, int]]:
    """The tokens of a directive's text: (kind, text, offset in the file)."""
    out = []
    for m in _TOKEN.finditer(body):
        kind = m.lastgroup
        if kind is None:
            break
        out.append((kind, m.group(kind), offset + m.start(kind)))
    return out


class _Condition:
    """A recursive-descent reader and evaluator of one condition (OR < AND < NOT)."""

    def __init__(self, tokens: list[tuple[str, str, int]], end: int, defines: Defines,
                 given: Defines):
        self.tokens = tokens
        self.index = 0
        self.end = end
        self.defines = defines
        self.given = given

    def peek(self) -> tuple[str, str, int]:
        if self.index < len(self.tokens):
            return self.tokens[self.index]
        return ("end", "", self.end)

    def take(self) -> tuple[str, str, int]:
        tok = self.peek()
        self.index += 1
        return tok

    def keyword(self, word: str) -> bool:
        kind, text, _ = self.peek()
        if kind == "name" and text.upper() == word:
            self.index += 1
            return True
        return False

    def expect(self, kind: str, text: str, what: str) -> tuple[str, str, int]:
        tok = self.take()
        if tok[0] != kind or (text and tok[1] != text):
            raise _ConditionError(tok, f"expected {what} in the condition, found "
                                  f"{_shown(tok)}")
        return tok

    def finish(self) -> None:
        tok = self.peek()
        if tok[0] != "end":
            raise _ConditionError(tok, f"unexpected {_shown(tok)} in the condition",
                                  "conditions combine operands with AND, OR and NOT")

    def expression(self) -> bool:
        value = self.conjunction()
        while self.keyword("OR"):
            value = self.conjunction() or value
        return value

    def conjunction(self) -> bool:
        value = self.negation()
        while self.keyword("AND"):
            value = self.negation() and value
        return value

    def negation(self) -> bool:
        if self.keyword("NOT"):
            return not self.negation()
        return self.operand()

    def operand(self) -> bool:
        tok = self.take()
        kind, text, _ = tok
        if kind == "punct" and text == "(":
            value = self.expression()
            self.expect("punct", ")", "')'")
            return value
        if kind == "number":
            return int(text) != 0
        if kind != "name":
            raise _ConditionError(tok, f"expected an operand in the condition, found "
                                  f"{_shown(tok)}",
                                  "for example defined(SIMULATION)")
        word = text.lower()
        if word in ("true", "false"):
            return word == "true"
        if word in _PROGRAM_QUERIES:
            raise _ConditionError(tok, f"'{text}' is not supported: it asks about the "
                                  "checked program, and conditional pragmas are resolved "
                                  "before the program is parsed")
        if word not in _OPERATORS:
            if self.peek()[1] == "(":
                raise _ConditionError(tok, f"unknown operator '{text}' in the condition",
                                      f"known: {', '.join(_OPERATORS)}, NOT, AND, OR")
            raise _ConditionError(tok, f"a bare name '{text}' is not a condition",
                                  f"write defined({text})")
        self.expect("punct", "(", f"'(' after {word}")
        name_tok = self.expect("name", "", "a name")
        if self.peek()[1] == ":":
            raise _ConditionError(name_tok, f"{word}({name_tok[1]}: ...) is not supported: "
                                  "it asks about the checked program, and conditional "
                                  "pragmas are resolved before the program is parsed",
                                  f"{word}(NAME) asks about a compiler definition")
        name = name_tok[1].upper()
        if word == "hasvalue":
            self.expect("punct", ",", "',' and a value in quotes")
            value = self.expect("string", "", "a value in quotes")[1][1:-1]
            result = name in self.defines and self.defines[name] == value
        elif word == "project_defined":
            result = name in self.given
        else:
            result = name in self.defines
        self.expect("punct", ")", "')'")
        return result
