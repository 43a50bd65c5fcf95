"""Parse ST text into a `CompilationUnit`, or into located diagnostics.

The lark LALR parser runs with the AST builder as its inline transformer, so no parse tree
is ever built (that is what makes parsing fast enough for 20k+ lines/s). Malformed input of
every kind (syntax errors, unterminated comments or strings, bad literals, empty files)
ends as an E00x diagnostic, never as an exception. Conditional pragmas (`{IF defined(X)}`)
are resolved on the text first, by `conditional`, so inactive code is never lexed.
"""

from __future__ import annotations

import re
from dataclasses import replace
from functools import lru_cache
from importlib import resources
from typing import Any

import lark
from lark import Token, Transformer
from lark.exceptions import UnexpectedToken
from lark.parsers.lalr_analysis import Shift

from ..diagnostics import Diagnostic, error
from ..source import SourceError, SourceFile, Span, read_source
from . import ast as A
from . import literals as L
from . import conditional, twincat
from .lexer import BAD_CHARACTER, COMMENT_NESTING, StLexer, nested_comment_pattern


class _Collector:
    """What one parse gathers besides the AST: the file name for spans, pragmas and the
    markers of unterminated comments and strings (tokens the grammar ignores),
    malformed literals, and the direct addresses the statements use."""

    def __init__(self, path: str, text: str) -> None:
        self.path = path
        self.text = text
        self.pragmas: list[Token] = []
        self.lexical_errors: list[tuple[str, Token]] = []
        self.literal_errors: list[tuple[Any, str]] = []
        self.direct_addresses: dict[str, A.Location] = {}


# The collector of the parse in progress; lark's callbacks have no other way to reach it.
_current: list[_Collector] = []


def _on_pragma(tok: Token) -> Token:
    _current[-1].pragmas.append(tok)
    return tok


def _on_bad_comment(tok: Token) -> Token:
    _current[-1].lexical_errors.append(("E002", tok))
    return tok


def _on_bad_string(tok: Token) -> Token:
    _current[-1].lexical_errors.append(("E003", tok))
    return tok


def _edit_terminal(term: Any) -> None:
    if term.name == "BLOCK_COMMENT":
        term.pattern.value = nested_comment_pattern(COMMENT_NESTING)


_ERROR_TERMINALS = r"""
// Fallbacks, tried only where the real comment/string terminals fail to match.
UNTERMINATED_COMMENT.2: /\(\*[\s\S]*/
UNTERMINATED_STRING.1: /'[^\n]*|"[^\n]*/
%ignore UNTERMINATED_COMMENT
%ignore UNTERMINATED_STRING
"""


@lru_cache(maxsize=1)
def _parser() -> lark.Lark:
    grammar = resources.files(__package__).joinpath("st.lark").read_text(encoding="utf-8")
    return lark.Lark(
        grammar + _ERROR_TERMINALS,
        parser="lalr",
        lexer=StLexer,
        maybe_placeholders=True,
        transformer=AstBuilder(),
        edit_terminals=_edit_terminal,
        lexer_callbacks={"PRAGMA": _on_pragma, "UNTERMINATED_COMMENT": _on_bad_comment,
                         "UNTERMINATED_STRING": _on_bad_string},
        cache=True,
    )


# ---------------------------------------------------------------- the AST builder


class BuildError(Exception):
    """A construct the grammar accepts but ST does not; becomes a diagnostic."""

    def __init__(self, code: str, tok_or_span: Any, message: str):
        super().__init__(message)
        self.code = code
        self.where = tok_or_span
        self.message = message


class _Labels(list):
    """The labels of one CASE branch, while the flat CASE element list is regrouped."""


class _TypeBlock(list):
    """The declarations of one TYPE block, with its TYPE keyword (pragmas before it
    belong to every declaration of the block)."""

    def __init__(self, keyword: Token, decls: list):
        super().__init__(decls)
        self.keyword = keyword


def _tspan(tok: Token) -> Span:
    return Span(_current[-1].path, tok.line, tok.column, tok.end_line, tok.end_column)


def _span_of(x: Any) -> Span:
    if isinstance(x, Token):
        return _tspan(x)
    return x.span


def _between(first: Any, last: Any) -> Span:
    return _span_of(first).to(_span_of(last))


def _literal_error(where: Any, message: str) -> None:
    _current[-1].literal_errors.append((where, message))


def _location(tok: Token) -> A.Location:
    text = tok.value[1:].upper()
    area, rest = text[0], text[1:]
    size = ""
    if rest and rest[0] in "XBWDL":
        size, rest = rest[0], rest[1:]
    if rest == "*":
        return A.Location(area, size, (), True, span=_tspan(tok))
    return A.Location(area, size, tuple(int(p) for p in rest.split(".")), span=_tspan(tok))


def _as_initializer(elements: list) -> Any:
    if len(elements) == 1 and not isinstance(elements[0], A.RepeatedInit):
        return elements[0]
    return A.ArrayInit(tuple(elements), span=_between(elements[0], elements[-1]))


def _split_parts(parts: list) -> tuple[tuple, tuple, tuple, tuple]:
    """Separate a POU's interleaved members and statements."""
    methods, props, actions, body = [], [], [], []
    for p in parts:
        if p is None:
            continue
        if isinstance(p, A.MethodDecl):
            methods.append(p)
        elif isinstance(p, A.PropertyDecl):
            props.append(p)
        elif isinstance(p, A.ActionDecl):
            actions.append(p)
        else:
            body.append(p)
    return tuple(methods), tuple(props), tuple(actions), tuple(body)


def _take_modifiers(children: list) -> tuple[tuple[str, ...], list]:
    """Split the leading modifiers (ABSTRACT, PUBLIC, ... as plain strings) off a rule's
    children; the first Token (the name) ends them."""
    i = 0
    while not isinstance(children[i], Token):
        i += 1
    return tuple(children[:i]), children[i:]


def _blocks_and_body(parts: list) -> tuple[tuple, tuple]:
    """Split a declaration's children into its VAR blocks and its statements."""
    blocks = tuple(p for p in parts if isinstance(p, A.VarBlock))
    body = tuple(p for p in parts if p is not None and not isinstance(p, A.VarBlock))
    return blocks, body


def _upper(tok: Token) -> str:
    return tok.value.upper()


# Binding strength of the binary operators, IEC 61131-3 table 71 (higher binds tighter).
PRECEDENCE = {"OR": 1, "OR_ELSE": 1, "XOR": 2, "AND": 3, "AND_THEN": 3, "=": 4, "<>": 4,
              "<": 5, ">": 5, "<=": 5, ">=": 5, "+": 6, "-": 6, "*": 7, "/": 7, "MOD": 7,
              "**": 8}


class AstBuilder(Transformer):
    """Lark callbacks, one per grammar rule or alias, that build AST nodes directly."""

    # -- file level

    def start(self, c):
        items: list = []
        attach = _PragmaAttacher(_current[-1])
        for item in c:
            if isinstance(item, _TypeBlock):
                block_pragmas = attach.before(item.keyword.start_pos)
                items.extend(replace(d, pragmas=block_pragmas + attach.before_node(d))
                             for d in item)
            elif isinstance(item, A.VarBlock):
                if item.section != "VAR_GLOBAL":
                    raise BuildError("E001", item.span,
                                     f"{item.section} must be inside a POU; only VAR_GLOBAL "
                                     "may stand at file level")
                items.append(attach.declaration(A.GlobalVarDecl(item, span=item.span)))
            elif isinstance(item, A.VarConfigBlock):
                raise BuildError("E001", item.span, "VAR_CONFIG must be inside a CONFIGURATION")
            elif isinstance(item, (A.ActionDecl, A.MethodDecl, A.PropertyDecl)):
                # CODESYS 2.3 exports write a POU's actions after its END_ keyword, and
                # text exports of CODESYS V3 and TwinCAT its methods and properties.
                items[-1] = self._attached(items[-1] if items else None, item, attach)
            else:
                items.append(attach.declaration(item))
        return items

    @staticmethod
    def _attached(owner: Any, member: Any, attach: "_PragmaAttacher") -> A.PouDecl:
        """`owner` with `member`, an ACTION, METHOD or PROPERTY written after the owner's
        END_ keyword, as one of its own (a METHOD or PROPERTY needs a FUNCTION_BLOCK or a
        PROGRAM before it, an ACTION any POU)."""
        kind = {A.ActionDecl: "ACTION", A.MethodDecl: "METHOD",
                A.PropertyDecl: "PROPERTY"}[type(member)]
        kinds = ("PROGRAM", "FUNCTION_BLOCK") if kind != "ACTION" else \
            ("PROGRAM", "FUNCTION_BLOCK", "FUNCTION")
        if not isinstance(owner, A.PouDecl) or owner.kind not in kinds:
            raise BuildError("E001", member.span, f"{kind} {member.name} must follow the "
                             f"{'POU' if kind == 'ACTION' else 'FUNCTION_BLOCK'} it "
                             "belongs to")
        member = replace(member, pragmas=attach.before_node(member))
        field = {"ACTION": "actions", "METHOD": "methods", "PROPERTY": "properties"}[kind]
        return replace(owner, **{field: getattr(owner, field) + (member,)})

    # -- POUs

    def program_decl(self, c):
        kw, name, *rest, end = c
        return self._pou("PROGRAM", kw, name, rest, end)

    def function_decl(self, c):
        kw, name, ret, *rest, end = c
        return self._pou("FUNCTION", kw, name, rest, end, return_type=ret)

    def function_block_decl(self, c):
        kw, *c = c
        mods, c = _take_modifiers(c)
        name, ext, impl, *rest, end = c
        return self._pou("FUNCTION_BLOCK", kw, name, rest, end, extends=ext and ext.value,
                         implements=tuple(impl or ()), modifiers=mods)

    def _pou(self, kind, kw, name, rest, end, **extra):
        blocks, parts = _blocks_and_body(rest)
        for block in blocks:
            if block.section == "VAR_INST":
                raise BuildError("E001", block.span, "VAR_INST is only allowed in a METHOD "
                                 "(it keeps a method's variable in the instance); declare "
                                 "it in VAR here")
        methods, props, actions, body = _split_parts(list(parts))
        return A.PouDecl(kind, name.value, blocks, body, methods=methods,
                         properties=props, actions=actions, span=_between(kw, end), **extra)

    def interface_decl(self, c):
        kw, name, ext, *members, end = c
        methods, props, actions, body = _split_parts(members)
        if actions:
            raise BuildError("E001", actions[0].span, "an INTERFACE cannot contain an ACTION")
        return A.InterfaceDecl(name.value, tuple(ext or ()), methods, props, span=_between(kw, end))

    def pou_modifier(self, c):
        return _upper(c[0])

    def method_decl(self, c):
        kw, *c = c
        mods, c = _take_modifiers(c)
        name, ret, *rest, end = c
        blocks, body = _blocks_and_body(rest)
        return A.MethodDecl(name.value, ret, blocks, body, mods, span=_between(kw, end))

    def property_decl(self, c):
        kw, *c = c
        mods, c = _take_modifiers(c)
        name, typ, *accessors, end = c
        getter = next((a for k, a in accessors if k == "GET"), None)
        setter = next((a for k, a in accessors if k == "SET"), None)
        return A.PropertyDecl(name.value, typ, getter, setter, mods, span=_between(kw, end))

    def _accessor(self, c):
        kw, *rest, end = c
        blocks, body = _blocks_and_body(rest)
        return (_upper(kw), A.Accessor(blocks, body, span=_between(kw, end)))

    property_get = _accessor
    property_set = _accessor

    def action_decl(self, c):
        kw, name, *body, end = c
        return A.ActionDecl(name.value, tuple(s for s in body if s is not None),
                            span=_between(kw, end))

    def name_list(self, c):
        return [q.value for q in c]

    def qualified_name(self, c):
        if len(c) == 1:
            return c[0]
        return Token.new_borrow_pos("NAME", ".".join(t.value for t in c), c[0])

    # -- types

    def type_block(self, c):
        keyword, *decls = c
        return _TypeBlock(keyword, decls)

    def type_decl(self, c):
        name, ext, spec, init = c if len(c) == 4 else (*c, None)
        return A.TypeDecl(name.value, spec, init and _as_initializer(init), ext and ext.value,
                          span=_tspan(name))

    def named_type(self, c):
        return A.NamedType(c[0].value, span=_tspan(c[0]))

    def string_type(self, c):
        kw, length = c
        return A.StringType(kw.type == "WSTRING", length, span=_tspan(kw))

    def string_length(self, c):
        return c[0]

    def array_type(self, c):
        kw, *dims, elem = c
        return A.ArrayType(tuple(dims), elem, span=_between(kw, elem))

    def array_range(self, c):
        if len(c) == 1:
            return A.Dimension(None, None, span=_tspan(c[0]))
        return A.Dimension(c[0], c[1], span=_between(c[0], c[1]))

    def subrange_type(self, c):
        base, low, high = c
        return A.SubrangeType(base.value, low, high, span=_between(base, high))

    def enum_type(self, c):
        *values, base = c
        return A.EnumType(tuple(values), base and base.value, span=_between(values[0], values[-1]))

    def based_enum_type(self, c):
        base, *values = c
        return A.EnumType(tuple(values), base.value, span=_between(base, values[-1]))

    def enum_value(self, c):
        name, value = c
        return A.EnumValue(name.value, value, span=_tspan(name))

    def _struct(self, c, union):
        kw, *decls = c
        members = tuple(d for group in decls for d in group)
        return A.StructType(members, union, span=_tspan(kw))

    def struct_type(self, c):
        return self._struct(c, False)

    def union_type(self, c):
        return self._struct(c, True)

    def pointer_type(self, c):
        kw, target = c
        return A.PointerType(_upper(kw), target, span=_between(kw, target))

    # -- variables

    def var_block(self, c):
        section, *rest = c
        quals = tuple(r for r in rest if isinstance(r, str) and not isinstance(r, Token))
        decls = tuple(d for r in rest if isinstance(r, list) for d in r)
        return A.VarBlock(_upper(section), quals, decls, span=_tspan(section))

    def var_section(self, c):
        return c[0]

    def var_qualifier(self, c):
        return _upper(c[0])

    def var_decl(self, c):
        *names, loc, typ, init = c
        location = loc and _location(loc)
        value = init and _as_initializer(init)
        return [A.VarDecl(n.value, typ, value, location, span=_tspan(n)) for n in names]

    def var_config_block(self, c):
        kw, *decls = c
        return A.VarConfigBlock(tuple(decls), span=_tspan(kw))

    def config_var_decl(self, c):
        *names, loc, typ, init = c
        return A.ConfigVarDecl(tuple(n.value for n in names), typ, init and _as_initializer(init),
                               loc and _location(loc), span=_between(names[0], names[-1]))

    def init_list(self, c):
        return list(c)

    def repeated_init(self, c):
        count, value = c
        return A.RepeatedInit(int(count.value.replace("_", "")), value,
                              span=_between(count, value) if value is not None else _tspan(count))

    def array_init(self, c):
        elements = c[0]
        return A.ArrayInit(tuple(elements), span=_between(elements[0], elements[-1]))

    def struct_init(self, c):
        return A.StructInit(tuple(c), span=_between(c[0], c[-1]))

    def field_init(self, c):
        name, value = c
        return A.FieldInit(name.value, value, span=_between(name, value))

    # -- configuration

    def configuration(self, c):
        kw, name, *elements, end = c
        return A.ConfigDecl(
            name.value,
            tuple(e for e in elements if isinstance(e, A.VarBlock)),
            tuple(e for e in elements if isinstance(e, A.VarConfigBlock)),
            tuple(e for e in elements if isinstance(e, A.ResourceDecl)),
            tuple(e for e in elements if isinstance(e, A.TaskDecl)),
            tuple(e for e in elements if isinstance(e, A.ProgramConfig)),
            span=_between(kw, end))

    def resource(self, c):
        kw, name, proc, *elements, end = c
        return A.ResourceDecl(
            name.value, proc and proc.value,
            tuple(e for e in elements if isinstance(e, A.VarBlock)),
            tuple(e for e in elements if isinstance(e, A.TaskDecl)),
            tuple(e for e in elements if isinstance(e, A.ProgramConfig)),
            span=_between(kw, end))

    def task_decl(self, c):
        kw, name, *settings = c
        return A.TaskDecl(name.value, tuple(s for s in settings if s is not None),
                          span=_tspan(name))

    def task_init(self, c):
        return (_upper(c[0]), c[1])

    def program_config(self, c):
        kw, retain, name, task, type_name, *args = c
        return A.ProgramConfig(name.value, task and task.value, type_name.value,
                               tuple(a for a in args if a is not None),
                               retain and _upper(retain), span=_tspan(name))

    # -- statements

    def assign(self, c):
        if len(c) == 2:
            target, value = c
            op = ":="
        else:
            target, op_tok, value = c
            op = _upper(op_tok)
        if not isinstance(target, (A.Name, A.Member, A.Index, A.Deref, A.BitAccess)):
            raise BuildError("E028", target.span, "the left side of an assignment must be a "
                             "variable, an element or a member")
        return A.Assign(target, value, op, span=_between(target, value))

    def call_stmt(self, c):
        expr = c[0]
        if not isinstance(expr, A.Call):
            hint = (f"a call needs parentheses: {expr.name}()" if isinstance(expr, A.Name)
                    else "a statement is an assignment (:=) or a call (...)")
            raise BuildError("E001", expr.span, f"this is not a statement; {hint}")
        return A.CallStmt(expr, span=expr.span)

    def if_stmt(self, c):
        kw, cond, body, *elsifs, else_body, end = c
        branches = (A.IfBranch(cond, body, span=_between(kw, cond)), *elsifs)
        return A.If(branches, else_body, span=_between(kw, end))

    def elsif_branch(self, c):
        kw, cond, body = c
        return A.IfBranch(cond, body, span=_between(kw, cond))

    def case_stmt(self, c):
        kw, selector, *elements, else_body, end = c
        branches: list[A.CaseBranch] = []
        labels: _Labels | None = None
        stmts: list = []
        for e in elements:
            if isinstance(e, _Labels):
                if labels is not None:
                    branches.append(A.CaseBranch(tuple(labels), tuple(stmts),
                                                 span=_between(labels[0], labels[-1])))
                labels, stmts = e, []
            elif e is not None:
                if labels is None:
                    raise BuildError("E001", e.span, "a statement after CASE ... OF needs a "
                                     "label before it (`1:` or `Idle:`)")
                stmts.append(e)
        if labels is not None:
            branches.append(A.CaseBranch(tuple(labels), tuple(stmts),
                                         span=_between(labels[0], labels[-1])))
        return A.Case(selector, tuple(branches), else_body, span=_between(kw, end))

    def case_labels(self, c):
        return _Labels(c)

    def case_range(self, c):
        return A.CaseRange(c[0], c[1], span=_between(c[0], c[1]))

    def for_stmt(self, c):
        kw, var, start, stop, step, body, end = c
        counter = A.Name(var.value, span=_tspan(var))
        return A.For(counter, start, stop, step, body, span=_between(kw, end))

    def while_stmt(self, c):
        kw, cond, body, end = c
        return A.While(cond, body, span=_between(kw, end))

    def repeat_stmt(self, c):
        kw, body, cond, end = c
        return A.Repeat(body, cond, span=_between(kw, end))

    def body(self, c):
        return tuple(s for s in c if s is not None)

    def exit_stmt(self, c):
        return A.Exit(span=_tspan(c[0]))

    def continue_stmt(self, c):
        return A.Continue(span=_tspan(c[0]))

    def return_stmt(self, c):
        return A.Return(span=_tspan(c[0]))

    def empty_stmt(self, c):
        return None

    # -- expressions

    def expression(self, c):
        """Fold `a op b op c ...` into Binary nodes by IEC precedence (all left-associative)."""
        operands = [c[0]]
        ops: list[str] = []

        def fold() -> None:
            right = operands.pop()
            left = operands.pop()
            operands.append(A.Binary(ops.pop(), left, right, span=_between(left, right)))

        for i in range(1, len(c), 2):
            op = c[i].value.upper()
            if op == "&":
                op = "AND"
            level = PRECEDENCE[op]
            while ops and PRECEDENCE[ops[-1]] >= level:
                fold()
            ops.append(op)
            operands.append(c[i + 1])
        while ops:
            fold()
        return operands[0]

    def unary(self, c):
        op, operand = c
        return A.Unary(_upper(op), operand, span=_between(op, operand))

    def member(self, c):
        base, name = c
        return A.Member(base, name.value, span=_between(base, name))

    def bit_access(self, c):
        base, bit = c
        return A.BitAccess(base, int(bit.value.replace("_", "")), span=_between(base, bit))

    def index(self, c):
        base, *indices = c
        return A.Index(base, tuple(indices), span=_between(base, indices[-1]))

    def deref(self, c):
        base, caret = c
        return A.Deref(base, span=_between(base, caret))

    def call(self, c):
        callee, *args, rpar = c
        return A.Call(callee, tuple(a for a in args if a is not None), span=_between(callee, rpar))

    def operator_call(self, c):
        """`MOD(a, b)`, `AND(a, b, c)`: the standard functions whose names are operator
        keywords, called like any function."""
        keyword, *args, rpar = c
        callee = A.Name(keyword.value.upper(), span=_tspan(keyword))
        return A.Call(callee, tuple(a for a in args if a is not None),
                      span=_between(keyword, rpar))

    def positional_arg(self, c):
        return A.Argument(None, c[0], span=c[0].span)

    def input_arg(self, c):
        name, value = c
        return A.Argument(name.value, value, span=_between(name, value or name))

    def output_arg(self, c):
        neg, name, target = c
        return A.Argument(name.value, target, True, neg is not None,
                          span=_between(neg or name, target or name))

    def name(self, c):
        return A.Name(c[0].value, span=_tspan(c[0]))

    def direct_address(self, c):
        location = _location(c[0])
        if not location.size and not location.wildcard:
            location = A.Location(location.area, "X", location.address, span=location.span)
        name = str(location)
        _current[-1].direct_addresses.setdefault(name, location)
        return A.DirectAddress(name, location, span=location.span)

    def this(self, c):
        return A.This(span=_tspan(c[0]))

    def super(self, c):
        return A.Super(span=_tspan(c[0]))

    # -- literals

    def _checked(self, tok, check, text=None):
        try:
            check(tok.value if text is None else text)
        except L.LiteralError as exc:
            _literal_error(tok, str(exc))

    def int_literal(self, c):
        tok = c[0]
        self._checked(tok, L.integer_value)
        return A.IntegerLiteral(tok.value, span=_tspan(tok))

    def real_literal(self, c):
        return A.RealLiteral(c[0].value, span=_tspan(c[0]))

    def bool_literal(self, c):
        return A.BoolLiteral(c[0].type == "TRUE", span=_tspan(c[0]))

    def string_literal(self, c):
        tok = c[0]
        self._checked(tok, L.string_value)
        return A.StringLiteral(tok.value, tok.type == "WSTRING_LITERAL", span=_tspan(tok))

    def duration_literal(self, c):
        self._checked(c[0], L.duration_ns)   # the range of its type: the checker's E007
        return A.DurationLiteral(c[0].value, span=_tspan(c[0]))

    def date_literal(self, c):
        self._checked(c[0], L.check_datetime)
        return A.DateTimeLiteral(c[0].value, span=_tspan(c[0]))

    def typed_int_literal(self, c):
        prefix, sign, tok = c
        text = (sign.value if sign is not None else "") + tok.value
        self._checked(tok, L.integer_value, text)
        return A.IntegerLiteral(text, prefix.value, span=_between(prefix, tok))

    def typed_real_literal(self, c):
        prefix, sign, tok = c
        text = (sign.value if sign is not None else "") + tok.value
        return A.RealLiteral(text, prefix.value, span=_between(prefix, tok))

    def typed_bool_literal(self, c):
        prefix, tok = c
        return A.BoolLiteral(tok.type == "TRUE", prefix.value, span=_between(prefix, tok))

    def typed_string_literal(self, c):
        prefix, tok = c
        self._checked(tok, L.string_value)
        return A.StringLiteral(tok.value, tok.type == "WSTRING_LITERAL", prefix.value,
                               span=_between(prefix, tok))

    def enum_literal(self, c):
        prefix, member = c
        return A.EnumLiteral(prefix.value, member.value, span=_between(prefix, member))


# ---------------------------------------------------------------- the LALR driver


@lru_cache(maxsize=1)
def _tables(parser: lark.Lark) -> tuple:
    inner = parser.parser.parser.parser
    table = inner.parse_table
    reductions = {rule: (len(rule.expansion), callback, rule.origin.name)
                  for rule, callback in inner.callbacks.items() if not isinstance(rule, str)}
    return (table.states, table.start_states["start"], table.end_states["start"], reductions,
            parser.parser.lexer)


# Tokens where parsing may resume after a syntax error (besides any token after a ';').
_SYNC = {"SEMICOLON", "END_IF", "END_CASE", "END_FOR", "END_WHILE", "END_REPEAT", "END_PROGRAM",
         "END_FUNCTION", "END_FUNCTION_BLOCK", "END_METHOD", "END_PROPERTY", "END_GET", "END_SET",
         "END_ACTION", "END_INTERFACE", "END_CONFIGURATION", "END_RESOURCE", "PROGRAM",
         "FUNCTION", "FUNCTION_BLOCK", "INTERFACE", "TYPE", "CONFIGURATION", "RESOURCE", "METHOD",
         "PROPERTY", "ACTION", "VAR", "VAR_INPUT", "VAR_OUTPUT", "VAR_IN_OUT", "VAR_GLOBAL",
         "VAR_EXTERNAL", "VAR_TEMP", "IF", "CASE", "FOR", "WHILE", "REPEAT", "RETURN", "ELSIF",
         "TASK", "_END_VAR", "_END_TYPE", "_END_STRUCT", "_END_UNION"}
# A state that accepts one of these is where a statement or a declaration may start.
_BOUNDARY = {"IF", "_END_VAR", "_END_TYPE", "_END_STRUCT", "END_RESOURCE", "END_CONFIGURATION"}
MAX_SYNTAX_ERRORS = 20


def _drive(parser: lark.Lark, text: str, errors: list) -> Any:
    """Run lark's LALR tables over the tokens of `text`, calling the AST builder.

    This is lark's own shift/reduce loop without the per-token overhead of its general
    interface (about 25% faster), plus error recovery: each syntax error is appended to
    `errors` as an UnexpectedToken and parsing resumes at the next point where the parser
    can go on (panic mode; an error within two tokens of the last recovery is taken as
    its consequence and not reported). Returns the result, or None after an error.
    """
    states, start_state, end_state, reductions, lexer = _tables(parser)
    state_stack = [start_state]
    value_stack: list = []

    def accepts(kind: str) -> bool:
        return kind in states[state_stack[-1]]

    def feed(token: Token) -> bool:
        """Shift `token` (reducing first as needed); True once the input is accepted."""
        kind = token.type
        before = state_stack[:]   # to name what was expected if this token is wrong
        while True:
            row = states[state_stack[-1]]
            try:
                action, arg = row[kind]
            except KeyError:
                raise UnexpectedToken(token, _expected_from(before, states, reductions)) from None
            if action is Shift:
                state_stack.append(arg)
                value_stack.append(token)
                return False
            size, callback, origin = reductions[arg]
            if size:
                children = value_stack[-size:]
                del state_stack[-size:]
                del value_stack[-size:]
            else:
                children = []
            value_stack.append(callback(children))
            state_stack.append(states[state_stack[-1]][origin][1])
            if kind == "$END" and state_stack[-1] == end_state:
                return True

    def resume_at(token: Token, after_semicolon: bool) -> bool:
        """Cut the stacks back to the innermost state that can go on with `token`: a
        keyword that opens or closes a block, or the first token after a ';' where a new
        statement or declaration may start."""
        if token.type == "SEMICOLON" or (token.type not in _SYNC and not after_semicolon):
            return False
        keyword = token.type in _SYNC
        for depth in range(len(state_stack), 0, -1):
            row = states[state_stack[depth - 1]]
            if (keyword or not _BOUNDARY.isdisjoint(row)) and \
                    _shifts(state_stack[:depth], token.type, states, reductions):
                del state_stack[depth:]
                del value_stack[depth - 1:]
                feed(token)
                return True
        return False

    tokens = lexer.tokens(text, accepts)
    quiet = 0          # tokens still to shift before a new error is reported
    last = None
    for token in tokens:
        last = token
        try:
            feed(token)
            quiet = max(0, quiet - 1)
            continue
        except UnexpectedToken as exc:
            if quiet == 0:
                errors.append(exc)
            if len(errors) >= MAX_SYNTAX_ERRORS:
                return None
        after_semicolon = False
        while token is not None and not resume_at(token, after_semicolon):
            after_semicolon = token.type == "SEMICOLON"
            token = next(tokens, None)
            last = token or last
        quiet = 2
        if token is None:
            break
    last_line = text.count("\n") + 1
    end_column = len(text) - (text.rfind("\n") + 1) + 1
    end = Token("$END", "", len(text), last_line, end_column, last_line, end_column)
    try:
        feed(end)
    except UnexpectedToken as exc:
        if quiet == 0 or not errors:
            errors.append(exc)
    return None if errors else value_stack[-1]


def _shifts(stack: list, kind: str, states: dict, reductions: dict) -> bool:
    """True when the parser in state `stack` would shift a `kind` token (or accept the
    input, for `$END`) after the reductions it implies."""
    trial = stack[:]
    while True:
        entry = states[trial[-1]].get(kind)
        if entry is None:
            return False
        action, arg = entry
        if action is Shift or kind == "$END":
            return True
        size, _, origin = reductions[arg]
        if size:
            del trial[-size:]
        goto = states[trial[-1]].get(origin)
        if goto is None:
            return True   # reduced to the start symbol: the input may end here
        trial.append(goto[1])


def _expected_from(stack: list, states: dict, reductions: dict) -> set[str]:
    """The terminals that the parser in state `stack` would really shift: LALR tables
    list lookaheads merged from other contexts, so each candidate is tried."""
    return {kind for kind in states[stack[-1]]
            if kind.isupper() and _shifts(stack, kind, states, reductions)}


# ---------------------------------------------------------------- syntax errors

_TERMINAL_WORDS = {
    "NAME": "an identifier", "INTEGER": "an integer", "REAL_NUMBER": "a real number",
    "SEMICOLON": "';'", "COLON": "':'", "COMMA": "','", "LPAR": "'('", "RPAR": "')'",
    "LSQB": "'['", "RSQB": "']'", "DOT": "'.'", "__ANON_0": "':='", "$END": "end of file",
    "STRING_LITERAL": "a string", "EQ": "'='", "PLUS": "'+'", "MINUS": "'-'", "STAR": "'*'",
    "SLASH": "'/'", "CARET": "'^'", "AMP": "'&'", "LT": "'<'", "GT": "'>'", "LE": "'<='",
    "GE": "'>='", "NE": "'<>'", "POW": "'**'", "LOCATION": "a direct address like %IX0.0",
}


def _describe_terminal(name: str, parser: lark.Lark) -> str:
    if name in _TERMINAL_WORDS:
        return _TERMINAL_WORDS[name]
    name = name.lstrip("_")
    try:
        pattern = parser.get_terminal(name).pattern
    except KeyError:
        pattern = None
    if pattern is not None and pattern.type == "str":
        value = pattern.value
        return value.upper() if value.isalpha() or "_" in value else f"'{value}'"
    return name


_EXPRESSION_START = {"NAME", "INTEGER", "BASED_INTEGER", "REAL_NUMBER", "STRING_LITERAL",
                     "WSTRING_LITERAL", "DURATION", "DATE_LITERAL", "TOD_LITERAL", "DT_LITERAL",
                     "TRUE", "FALSE", "THIS", "SUPER", "LPAR", "MINUS", "PLUS", "NOT", "STRING",
                     "WSTRING", "MOD", "AND", "OR", "XOR",   # these four: MOD(a, b), ...
                     "LOCATION"}
# A syntax error names a group as one thing when the terminals marking it are all expected;
# then every terminal of the group is left out of the list.
_EXPECTED_GROUPS = [
    ("a statement", {"IF", "CASE", "FOR", "WHILE", "REPEAT", "RETURN"},
     _EXPRESSION_START | {"IF", "CASE", "FOR", "WHILE", "REPEAT", "EXIT", "CONTINUE", "RETURN",
                          "SEMICOLON"}),
    ("an expression", {"NAME", "INTEGER", "REAL_NUMBER", "LPAR", "MINUS", "NOT"},
     _EXPRESSION_START),
    ("an operator", {"PLUS", "STAR", "SLASH", "MOD", "EQ", "LT", "AND", "OR"},
     {"PLUS", "MINUS", "STAR", "SLASH", "MOD", "POW", "EQ", "NE", "LT", "GT", "LE", "GE",
      "AND", "OR", "XOR", "AMP", "AND_THEN", "OR_ELSE"}),
    ("a VAR block", {"VAR", "VAR_INPUT", "VAR_OUTPUT"},
     {"VAR", "VAR_INPUT", "VAR_OUTPUT", "VAR_IN_OUT", "VAR_TEMP", "VAR_GLOBAL", "VAR_EXTERNAL",
      "VAR_STAT", "VAR_INST", "VAR_ACCESS", "VAR_CONFIG"}),
]


def _summarise_expected(expected: set[str], parser: lark.Lark) -> set[str]:
    words = set()
    remaining = {t for t in expected if not t.startswith("UNTERMINATED")}
    for label, markers, members in _EXPECTED_GROUPS:
        if markers <= expected:
            words.add(label)
            remaining -= members
    return words | {_describe_terminal(t, parser) for t in remaining}


def _describe_token(tok: Token) -> str:
    if tok.type == "$END":
        return "end of file"
    text = tok.value if len(tok.value) <= 30 else tok.value[:27] + "..."
    return f"'{text}'"


def _syntax_diagnostic(exc: UnexpectedToken, path: str, text: str) -> Diagnostic:
    parser = _parser()
    tok = exc.token
    if tok.type == BAD_CHARACTER:
        span = Span(path, tok.line, tok.column, tok.line, tok.column + 1)
        return error("E001", span, f"unexpected character {tok.value!r}")
    if tok.type == "$END":
        # Just after the last character that is not white space, so that the message
        # shows the line where the text stops, not an empty line past it.
        body = text.rstrip()
        line = body.count("\n") + 1
        column = len(body) - (body.rfind("\n") + 1) + 1
        span = Span(path, line, column, line, column + 1)
    else:
        span = _tspan_at(tok, path)
    expected = sorted(_summarise_expected(set(exc.expected), parser))
    shown = ", ".join(expected[:8]) + (", ..." if len(expected) > 8 else "")
    message = f"unexpected {_describe_token(tok)}"
    notes = [f"expected {shown}"] if expected else []
    ends = sorted(t for t in exc.expected if t.startswith("END_"))
    if "NAME" in exc.expected and tok.value[:1].isalpha() and tok.type != "NAME" \
            and not tok.type.startswith("END_"):
        notes.append(f"{tok.value.upper()} is a keyword of ST and cannot be used as a name")
    elif tok.type == "$END" and ends:
        notes.append(f"the file ends before {' or '.join(ends)}")
    elif tok.type.startswith("END_") and ends and tok.type not in ends:
        # An END_ keyword where another block is still open: END_PROGRAM after an IF
        # without its END_IF, say.
        notes.append(f"is {' or '.join(ends)} missing before it?")
    elif "SEMICOLON" in exc.expected:
        notes.append("is a ';' missing before it?")
    return error("E001", span, message, *notes)


def _tspan_at(tok: Token, path: str) -> Span:
    return Span(path, tok.line, tok.column, tok.end_line or tok.line,
                tok.end_column or tok.column + len(tok.value))


# ---------------------------------------------------------------- pragmas


_GAP = re.compile(r"(?:\s|//[^\n]*|\(\*[\s\S]*?\*\)|\{[^}]*\})*")


class _PragmaAttacher:
    """Gives each declaration the pragmas written directly before it (only whitespace,
    comments and other pragmas between), as CODESYS places `{attribute ...}`."""

    def __init__(self, collector: _Collector):
        self.text = collector.text
        self.pragmas = collector.pragmas
        self.line_starts = [0] + [m.end() for m in re.finditer("\n", self.text)]

    def before(self, offset: int) -> tuple[str, ...]:
        """The pragmas that end in the gap just before character `offset`."""
        return tuple(p.value for p in self.pragmas
                     if p.end_pos <= offset and _GAP.fullmatch(self.text, p.end_pos, offset))

    def before_node(self, node: Any) -> tuple[str, ...]:
        """The pragmas just before the start of `node`'s span."""
        return self.before(self.line_starts[node.span.line - 1] + node.span.column - 1)

    def declaration(self, node: Any) -> Any:
        """`node` with its pragmas, and those of its methods, properties and actions."""
        if not self.pragmas or not hasattr(node, "pragmas"):
            return node
        changes: dict[str, Any] = {"pragmas": self.before_node(node)}
        for name in ("methods", "properties", "actions"):
            if hasattr(node, name):
                changes[name] = tuple(replace(m, pragmas=self.before_node(m))
                                      for m in getattr(node, name))
        return replace(node, **changes)


# ---------------------------------------------------------------- entry points


def parse_text(text: str, path: str = "<string>", defines: conditional.Defines | None = None
               ) -> tuple[A.CompilationUnit | None, list[Diagnostic]]:
    """Parse ST source text. Returns the unit (None on a syntax error) and diagnostics.
    `defines` are the compiler definitions its `{IF defined(...)}` pragmas see."""
    text, directive_errors = conditional.resolve(text, path, defines)
    if directive_errors:
        return None, directive_errors
    parser = _parser()
    collector = _Collector(path, text)
    _current.append(collector)
    diags: list[Diagnostic] = []
    try:
        syntax: list[UnexpectedToken] = []
        try:
            items = _drive(parser, text, syntax)
        except BuildError as b:
            span = b.where if isinstance(b.where, Span) else _tspan(b.where)
            items = None
            diags.append(error(b.code, span, b.message))
        lexical = _lexical_diagnostics(collector, path)
        if lexical:
            # What follows an unterminated comment or string is rarely worth reporting.
            first = lexical[0].span.line
            diags = [d for d in diags if d.span.line < first]
            syntax = [e for e in syntax if e.token.line is not None and e.token.line < first]
        diags = [_syntax_diagnostic(e, path, text) for e in syntax] + diags + lexical
        diags += [error("E007", _span_of(where), f"invalid literal: {message}")
                  for where, message in collector.literal_errors]
        if items is None or diags:
            return None, sorted(diags, key=lambda d: (d.span.line, d.span.column))
        if not items:
            return None, [error("E006", Span(path, 1, 1, 1, 1),
                                "the file holds no declarations (no PROGRAM, FUNCTION, "
                                "FUNCTION_BLOCK, TYPE, VAR_GLOBAL or CONFIGURATION)")]
        return A.CompilationUnit(path, tuple(items), tuple(collector.direct_addresses.values()),
                                 _message_pragmas(collector.pragmas),
                                 span=Span(path, 1, 1, 1, 1)), []
    finally:
        _current.pop()


_MESSAGE = re.compile(r"\{\s*(warning|error|info|text)\s+(?:[0-9]+\s+)?'(.*)'\s*\}\Z",
                      re.IGNORECASE | re.DOTALL)


def _message_pragmas(pragmas: list[Token]) -> tuple[A.MessagePragma, ...]:
    """The message pragmas among the pragma tokens of a parse."""
    found = []
    for tok in pragmas:
        m = _MESSAGE.match(tok.value)
        if m is not None:
            # (an ignored token carries no end position: the pragma's own first line)
            first = tok.value.split("\n", 1)[0]
            span = Span(_current[-1].path, tok.line, tok.column, tok.line,
                        tok.column + len(first))
            found.append(A.MessagePragma(m.group(1).lower(), m.group(2), span=span))
    return tuple(found)


def _lexical_diagnostics(collector: _Collector, path: str) -> list[Diagnostic]:
    out = []
    for code, tok in collector.lexical_errors:
        span = Span(path, tok.line, tok.column, tok.line, tok.column + 2)
        if code == "E002":
            out.append(error(code, span, "unterminated comment: this '(*' has no matching '*)'"))
        else:
            out.append(error(code, Span(path, tok.line, tok.column, tok.line, tok.column + 1),
                             "unterminated string: the quote is not closed on this line"))
    return out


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
