"""The AST builder's callbacks for statements: assignments, calls, IF, CASE (its flat
element list regrouped into branches), FOR, WHILE, REPEAT, EXIT, CONTINUE, RETURN.

Owns `StatementBuilder`, a mixin of `parser.AstBuilder`; it must not build expressions
(`build_expressions`) nor declarations.
"""

from __future__ import annotations

from . import ast as A
from .parse_state import BuildError, between, token_span, upper


class _Labels(list):
    """The labels of one CASE branch, while the flat CASE element list is regrouped."""


class StatementBuilder:
    """Builds statements."""

    def assign(self, c):
        if len(c) == 2:
            target, value = c
            op = ":="
        else:
            target, op_tok, value = c
            op = upper(op_tok)
        if not isinstance(target, (A.Name, A.Member, A.Index, A.Deref, A.BitAccess)):
            raise BuildError("E028", target.span, "the left side of an assignment must be a "
                             "variable, an element or a member")
        return A.Assign(target, value, op, span=between(target, value))

    def call_stmt(self, c):
        expr = c[0]
        if not isinstance(expr, A.Call):
            hint = (f"a call needs parentheses: {expr.name}()" if isinstance(expr, A.Name)
                    else "a statement is an assignment (:=) or a call (...)")
            raise BuildError("E001", expr.span, f"this is not a statement; {hint}")
        return A.CallStmt(expr, span=expr.span)

    def if_stmt(self, c):
        kw, cond, body, *elsifs, else_body, end = c
        branches = (A.IfBranch(cond, body, span=between(kw, cond)), *elsifs)
        return A.If(branches, else_body, span=between(kw, end))

    def elsif_branch(self, c):
        kw, cond, body = c
        return A.IfBranch(cond, body, span=between(kw, cond))

    def case_stmt(self, c):
        kw, selector, *elements, else_body, end = c
        branches: list[A.CaseBranch] = []
        labels: _Labels | None = None
        stmts: list = []
        for e in elements:
            if isinstance(e, _Labels):
                if labels is not None:
                    branches.append(A.CaseBranch(tuple(labels), tuple(stmts),
                                                 span=between(labels[0], labels[-1])))
                labels, stmts = e, []
            elif e is not None:
                if labels is None:
                    raise BuildError("E001", e.span, "a statement after CASE ... OF needs a "
                                     "label before it (`1:` or `Idle:`)")
                stmts.append(e)
        if labels is not None:
            branches.append(A.CaseBranch(tuple(labels), tuple(stmts),
                                         span=between(labels[0], labels[-1])))
        return A.Case(selector, tuple(branches), else_body, span=between(kw, end))

    def case_labels(self, c):
        return _Labels(c)

    def case_range(self, c):
        return A.CaseRange(c[0], c[1], span=between(c[0], c[1]))

    def for_stmt(self, c):
        kw, var, start, stop, step, body, end = c
        counter = A.Name(var.value, span=token_span(var))
        return A.For(counter, start, stop, step, body, span=between(kw, end))

    def while_stmt(self, c):
        kw, cond, body, end = c
        return A.While(cond, body, span=between(kw, end))

    def repeat_stmt(self, c):
        kw, body, cond, end = c
        return A.Repeat(body, cond, span=between(kw, end))

    def body(self, c):
        return tuple(s for s in c if s is not None)

    def exit_stmt(self, c):
        return A.Exit(span=token_span(c[0]))

    def continue_stmt(self, c):
        return A.Continue(span=token_span(c[0]))

    def return_stmt(self, c):
        return A.Return(span=token_span(c[0]))

    def empty_stmt(self, c):
        return None
