"""The lexer's regular expressions give the same matches on every Python the package
supports. Possessive quantifiers (`*+`, `++`, `?+`, `{m,n}+`) and atomic groups `(?>...)`
are new in 3.11 and were wrong before 3.11.5 (CPython gh-106052: a possessive loop whose
last try failed part-way, e.g. at a lookahead, made the whole match fail): on Debian 12's
Python 3.11.2 every `(* ... *)` comment was reported as E002, unterminated."""

from __future__ import annotations

import copy
import itertools
import re
from pathlib import Path

import pytest

from st_runtime.frontend import lexer
from st_runtime.frontend.lexer import COMMENT_NESTING, StLexer, nested_comment_pattern
from st_runtime.frontend.parser import _parser, parse_file, parse_text

try:  # the regex parser of `re`, sre_parse before 3.11
    from re import _parser as sre_parse  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover
    import sre_parse  # type: ignore[no-redef]

ROOT = Path(__file__).resolve().parents[1]
COMMENT = re.compile(nested_comment_pattern(COMMENT_NESTING))


def _lexer() -> StLexer:
    # The lark callbacks record diagnostics of a parse in progress; tokens alone need none.
    lx = StLexer(_parser().lexer_conf)
    lx.callbacks = {}
    return lx


def tokens(text: str) -> list[tuple[str, str]]:
    return [(t.type, t.value) for t in _lexer().tokens(text, lambda kind: False)]


def values(text: str) -> list[str]:
    return [value for _, value in tokens(text)]


def reference_comment_end(text: str, depth: int = COMMENT_NESTING) -> int | None:
    """The rule written out: a comment opens with `(*` and ends at the `*)` that balances
    it, `(*` and `*)` read left to right (so `(*)` opens and does not close), nesting at
    most `depth` deep; None if it is not closed or nests deeper."""
    assert text.startswith("(*")
    level, i = 0, 0
    while i < len(text) - 1:
        pair = text[i:i + 2]
        if pair == "(*":
            level += 1
            if level > depth:
                return None
            i += 2
        elif pair == "*)":
            level -= 1
            i += 2
            if level == 0:
                return i
        else:
            i += 1
    return None


def _risky_nodes(pattern: str) -> list[str]:
    """The possessive repeats and atomic groups in a regex, found by `re`'s own parser
    (a text search would take `\\*+`, one or more stars, for one)."""
    found = []

    def walk(items) -> None:
        for op, arg in items:
            name = str(op)
            if name in ("POSSESSIVE_REPEAT", "ATOMIC_GROUP"):
                found.append(name)
            for sub in arg if isinstance(arg, (tuple, list)) else ():
                if isinstance(sub, sre_parse.SubPattern):
                    walk(sub)
                elif isinstance(sub, (tuple, list)):
                    for s in sub:
                        if isinstance(s, sre_parse.SubPattern):
                            walk(s)

    walk(sre_parse.parse(pattern))
    return found


def test_the_walk_finds_possessive_repeats_and_atomic_groups():
    assert _risky_nodes(r"a(?:b|c)*+d") == ["POSSESSIVE_REPEAT"]
    assert _risky_nodes(r"x|(?>ab*)") == ["ATOMIC_GROUP"]
    assert _risky_nodes(r"(?P<g>\*+[^)]*)") == []


def test_no_possessive_quantifier_or_atomic_group_in_the_lexer():
    """Caught on any Python, not only on the old ones that get them wrong."""
    assert _risky_nodes(nested_comment_pattern(COMMENT_NESTING)) == []
    assert _risky_nodes(_lexer().master.pattern) == []


@pytest.mark.parametrize("text, expected", [
    # CODESYS nests comments: the first `*)` closes the inner one only.
    ("(* a (* nested *) comment *) x", ["x"]),
    ("(**) x", ["x"]),
    ("(***) x", ["x"]),
    # `*` and `(` that neither close nor open a comment are comment text.
    ("(* a * b ( c ) d *) x", ["x"]),
    ("(* 2*(3) *) x", ["x"]),
    # `(*)` opens (and does not close) a comment: the next `*)` closes it.
    ("(*)*) x", ["x"]),
    ("(* (*) *) *) x", ["x"]),
    ("(* ** *) x (* ((( *) y", ["x", "y"]),
    ("(* line 1\n   line 2 *)\nx", ["x"]),
    # `//` in a block comment is comment text; `(*` in a line comment opens nothing.
    ("(* // *) x", ["x"]),
    ("// (* x\ny", ["y"]),
    ("a (* 1 *) b (* 2 (* 3 *) *) c", ["a", "b", "c"]),
])
def test_comments_are_skipped(text, expected):
    assert values(text) == expected


def test_comment_markers_in_strings_are_string_text():
    """A string literal ends at its closing quote; `$'` is a quote inside it."""
    assert tokens("s := '(* not a comment *)';") == [
        ("NAME", "s"), (tokens(":=")[0][0], ":="),
        ("STRING_LITERAL", "'(* not a comment *)'"), (tokens(";")[0][0], ";")]
    assert tokens("'$'(*' x") == [("STRING_LITERAL", "'$'(*'"), ("NAME", "x")]
    assert tokens("(* 'it *) x") == [("NAME", "x")]


def test_nesting_up_to_the_limit_is_a_comment_and_deeper_is_not():
    deepest = "(*" * COMMENT_NESTING + " x " + "*)" * COMMENT_NESTING
    assert COMMENT.fullmatch(deepest)
    assert values(deepest + " y") == ["y"]
    too_deep = "(*" * (COMMENT_NESTING + 1) + " x " + "*)" * (COMMENT_NESTING + 1)
    assert COMMENT.match(too_deep) is None


def test_comment_pattern_follows_the_rule_on_every_short_text():
    """Every text of `(*` and up to 7 of `(`, `*`, `)` and `a`, at nesting limits 1 to 3
    and the lexer's: the regex ends the comment where the rule does, or fails with it."""
    for depth in (1, 2, 3, COMMENT_NESTING):
        pattern = re.compile(nested_comment_pattern(depth))
        for length in range(0, 8):
            for rest in itertools.product("(*)a", repeat=length):
                text = "(*" + "".join(rest)
                m = pattern.match(text)
                assert (m.end() if m else None) == reference_comment_end(text, depth), \
                    (depth, text)


def test_unterminated_comment_is_e002_and_closed_ones_are_not():
    program = "PROGRAM P\nVAR x : INT; END_VAR\n{}\nx := 1;\nEND_PROGRAM\n"
    unit, diags = parse_text(program.format("(* a (* nested *) comment, * and ( *)"))
    assert unit is not None and diags == []
    unit, diags = parse_text(program.format("(* opened (* nested *) never closed"))
    assert unit is None and [(d.code, d.span.line, d.span.column) for d in diags] == \
        [("E002", 3, 1)]


@pytest.mark.parametrize("path", sorted(
    str(p.relative_to(ROOT)) for p in [*(ROOT / "st_runtime").rglob("*.st"),
                                       *(ROOT / "programs" / "winder").glob("*.st")]))
def test_bundled_sources_parse(path):
    """What showed the bug: these all begin with a comment."""
    _, unit, diags = parse_file(str(ROOT / path))
    assert diags == [] and unit is not None


def test_lexer_ignores_a_stale_comment_terminal():
    """The grammar's BLOCK_COMMENT terminal cannot nest (and a terminal edited after
    loading would not reach a lark grammar cache written before the edit): whatever the
    terminal holds, the comment pattern comes from the lexer."""
    conf = copy.deepcopy(_parser().lexer_conf)
    for term in conf.terminals:
        if term.name == "BLOCK_COMMENT":
            term.pattern.value = r"\(\*[\s\S]*?\*\)"  # the grammar's own, not nesting
    lx = StLexer(conf)
    lx.callbacks = {}
    assert [t.value for t in lx.tokens("(* a (* b *) c *) x", lambda kind: False)] == ["x"]
    assert lexer.nested_comment_pattern(COMMENT_NESTING) in lx.master.pattern


LINE = "  x := y * (a + b); (not code) * ) ( 'text' // more\n"


@pytest.mark.parametrize("name, text, expected", [
    ("closed", "(*" + LINE * 20000 + "*) z", ["z"]),
    ("nested", "(*" + "(* a (* b *) c *)" * 60000 + "*) z", ["z"]),
    ("stars", "(*" + "*" * 1_000_000 + ") z", ["z"]),
])
def test_a_megabyte_comment_lexes(name, text, expected):
    """About 1 MB of comment lexes in tens of milliseconds; backtracking that is not
    linear would not end in the suite's time (no timed assertion: the suite's run is the
    bound, and a hang is a failure too)."""
    assert values(text) == expected


def test_a_megabyte_unterminated_comment_is_no_match():
    assert COMMENT.match("(*" + LINE * 20000) is None
    assert COMMENT.match("(*" + "( * " * 250_000) is None
    assert COMMENT.match("(*" + "(* a (* b *) c *)" * 60000) is None
