"""The semantic checker: types every expression, resolves every name, validates every
statement, and reports what IEC 61131-3 (in its CODESYS/TwinCAT reading) rejects.

Its result, `CheckedProgram`, is the only thing the compiler accepts: the units, the
global scope, and side tables giving the type of each expression and the symbol each
name or member denotes (keyed by `id()` of the AST node; the program keeps the nodes alive).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Optional

from ..diagnostics import Diagnostic, error, warning
from ..frontend import ast as A
from ..frontend import literals as L
from ..source import Span
from . import stdlib
from . import types as T
from .constants import const_int
from .namespaces import qualify
from .index import (GlobalScope, Indexer, PouSymbol, PropertySymbol, VarSymbol, did_you_mean,
                    fb_init_arguments, is_direct_address)


@dataclass(eq=False)
class CheckedProgram:
    """A program that passed the checker: what the compiler needs, and nothing unchecked."""

    units: list[A.CompilationUnit]
    scope: GlobalScope
    types: dict[int, T.Type] = field(default_factory=dict)
    symbols: dict[int, Any] = field(default_factory=dict)

    def type_of(self, expr: A.Node) -> T.Type:
        """The type the checker gave `expr`."""
        return self.types[id(expr)]

    def symbol_of(self, node: A.Node) -> Any:
        """The symbol (VarSymbol, PouSymbol, PropertySymbol, EnumType, StdFunction,
        conversion) a Name, Member or call target denotes."""
        return self.symbols.get(id(node))


@dataclass(eq=False)
class Conversion:
    """A resolved `X_TO_Y` / `TO_Y` call target; `kind` as stdlib.conversion gives it
    (convert, trunc, from_bcd, to_bcd)."""

    name: str
    source: Optional[T.Type]
    target: T.Type
    kind: str = "convert"


@dataclass(eq=False)
class ActionRef:
    """A call target that is an ACTION of a POU."""

    pou: PouSymbol
    action: A.ActionDecl


@dataclass(eq=False)
class ResultValue:
    """A name that denotes the result of the FUNCTION, METHOD or property GET it is in."""

    pou_name: str
    type: T.Type


@dataclass
class Context:
    """Where a body is being checked: the POU whose variables are visible, the FB for
    THIS/SUPER, the name that denotes the result value, and loop nesting."""

    pou: PouSymbol
    fb: Optional[PouSymbol]
    result_name: Optional[str] = None
    result_type: T.Type = T.VOID
    loops: int = 0
    in_function: bool = False


_CMP_OPS = {"=", "<>", "<", ">", "<=", ">="}
_LOGIC_OPS = {"AND", "OR", "XOR", "AND_THEN", "OR_ELSE"}
_SIZE_BITS = {"X": 1, "B": 8, "W": 16, "D": 32, "L": 64}


def check(units: list[A.CompilationUnit]) -> tuple[CheckedProgram, list[Diagnostic]]:
    """Index and check a whole program (all its files together)."""
    units = qualify(units)
    indexer = Indexer()
    scope = indexer.index(units)
    checker = Checker(scope, indexer)
    program = CheckedProgram(units, scope, checker.types, checker.symbols)
    for unit in units:
        checker.check_unit(unit)
    checker.check_overlaps()
    return program, indexer.diags + checker.diags


class Checker:
    """Checks bodies, initial values and configurations against an indexed scope."""

    def __init__(self, scope: GlobalScope, indexer: Indexer):
        self.scope = scope
        self.indexer = indexer
        self.diags: list[Diagnostic] = []
        self.types: dict[int, T.Type] = {}
        self.symbols: dict[int, Any] = {}
        self._expr_rules: dict[type, Callable[[Any, Context, Optional[T.Type]], T.Type]] = {
            A.IntegerLiteral: self._int_literal, A.RealLiteral: self._real_literal,
            A.BoolLiteral: self._bool_literal, A.StringLiteral: self._string_literal,
            A.DurationLiteral: self._duration_literal, A.DateTimeLiteral: self._datetime_literal,
            A.EnumLiteral: self._enum_literal, A.Name: self._name, A.This: self._this,
            A.DirectAddress: self._direct_address, A.QualifiedName: self._qualified_name,
            A.Super: self._super, A.Member: self._member, A.BitAccess: self._bit_access,
            A.Index: self._index, A.Deref: self._deref, A.Call: self._call_expr,
            A.Unary: self._unary, A.Binary: self._binary,
        }
        self._stmt_rules: dict[type, Callable[[Any, Context], None]] = {
            A.Assign: self._assign, A.CallStmt: self._call_stmt, A.If: self._if,
            A.Case: self._case, A.For: self._for, A.While: self._while, A.Repeat: self._repeat,
            A.Exit: self._exit, A.Continue: self._continue, A.Return: lambda s, ctx: None,
        }

    def check_overlaps(self) -> None:
        """W005: two located variables that share bits of the image (`%IX0.1` lies in
        `%IW0`): on a real PLC they alias each other, which is rarely what was meant.
        W006 instead for a %Q or %M pair of one POU or of the globals, the same address
        twice included: stplc keeps a copy of each, so one sees a write to the other only
        at the next scan, where a PLC's program sees it at once."""
        seen: dict[str, list[tuple[int, int, str, VarSymbol]]] = {}
        owned = [("", v) for v in self.scope.globals.values()] + [
            (pou.name.upper(), v) for pou in self.scope.pous.values() if not pou.standard
            for v in pou.vars.values()]
        for owner, sym in owned:
            loc = sym.decl.location if sym.decl is not None else None
            if loc is None or loc.wildcard or not loc.address:
                continue
            size = loc.size or "X"
            if size == "X":
                first = loc.address[0] * 8 + (loc.address[1] if len(loc.address) > 1 else 0)
                last = first
            else:
                first = loc.address[0] * 8
                last = first + _SIZE_BITS[size] - 1
            own_copies = loc.area in "QM"     # inputs are only loaded, never stored
            clashes = [(own_copies and other_owner == owner, other)
                       for low, high, other_owner, other in seen.get(loc.area, [])
                       if low <= last and first <= high
                       and ((own_copies and other_owner == owner) or (low, high) != (first, last))]
            if clashes:
                same, other = max(clashes, key=lambda clash: clash[0])   # W006 first
                direct = is_direct_address(other)
                message = f"{loc} overlaps {other.decl.location}" + \
                    ("" if direct else f" of '{other.name}'")
                if same:
                    where = "POU" if owner else "globals" if not (
                        direct or is_direct_address(sym)) else "globals (a direct address " \
                        "is a global variable)"
                    message += (f" in the same {where}: stplc updates one from the other "
                                "only at the next scan")
                first_seen = f"{other.name} is used directly at {other.span}" if direct else \
                    f"'{other.name}' is declared at {other.span}"
                self.diags.append(warning(
                    "W006" if same else "W005", loc.span, message,
                    f"{first_seen}; on a PLC both name the same bits of the image"))
            seen.setdefault(loc.area, []).append((first, last, owner, sym))

    def err(self, code: str, span: Span, message: str, *notes: str) -> None:
        """Report an error."""
        self.diags.append(error(code, span, message, *notes))

    # ---------------------------------------------------------------- declarations

    def check_unit(self, unit: A.CompilationUnit) -> None:
        """Check every declaration of one file, and report its message pragmas."""
        for message in unit.messages:
            # {warning} and {error} as CODESYS reports them (C0373); {info} and {text}
            # only inform, which a diagnostic here does not do.
            if message.kind == "warning":
                self.diags.append(warning("W007", message.span, message.text))
            elif message.kind == "error":
                self.err("E017", message.span, message.text)
        for item in unit.items:
            if isinstance(item, A.PouDecl):
                pou = self.scope.pous.get(item.name.upper())
                if pou is not None and pou.decl is item:
                    self._check_pou(pou)
            elif isinstance(item, A.InterfaceDecl):
                self._check_interface(item)
            elif isinstance(item, A.GlobalVarDecl):
                table = self.scope.globals
                if item.namespace is not None:   # a qualified_only list's are keyed GVL.x
                    table = {v.decl.name.upper(): v for v in table.values()
                             if v.namespace == item.namespace.upper() and v.decl is not None}
                self._check_var_block(item.block, Context(_GLOBAL_POU, None), table)
            elif isinstance(item, A.TypeDecl):
                self._check_type_init(item)
            elif isinstance(item, A.ConfigDecl):
                self._check_config(item)

    def _check_type_init(self, decl: A.TypeDecl) -> None:
        t = self.scope.types.get(decl.name.upper())
        if t is None:
            return
        ctx = Context(_GLOBAL_POU, None)
        if isinstance(decl.spec, A.StructType) and isinstance(t, T.StructType):
            for member in decl.spec.members:
                m = t.members.get(member.name.upper())
                if m is not None and member.init is not None:
                    self._initializer(m.type, member.init, ctx)
        if decl.init is not None:
            self._initializer(t, decl.init, ctx)

    def _check_var_block(self, block: A.VarBlock, ctx: Context, table: dict[str, VarSymbol]) -> None:
        for decl in block.decls:
            sym = table.get(decl.name.upper())
            if sym is None or sym.decl is not decl:
                continue
            if decl.location is not None:
                self._check_location(decl, sym.type)
            instance = T.strip(sym.type)
            if isinstance(instance, T.PouInstanceType) and \
                    "ABSTRACT" in _modifiers(instance.pou.decl) and \
                    block.section not in ("VAR_IN_OUT", "VAR_EXTERNAL"):
                self.err("E016", decl.span, f"'{decl.name}' is an instance of {instance.pou.name}"
                         ", which is ABSTRACT", "declare an instance of a function block that "
                         "extends it, or a REFERENCE TO / POINTER TO it")
            if fb_init_arguments(sym):
                self._check_fb_init_arguments(sym, ctx)
            self._check_variable_length(decl, sym.type, block.section)
            if decl.init is not None:
                self._initializer(sym.type, decl.init, ctx)
            elif block.constant and block.section not in ("VAR_EXTERNAL", "VAR_IN_OUT"):
                # (a VAR_IN_OUT CONSTANT is the caller's variable, passed read-only)
                self.err("E022", decl.span, f"the CONSTANT '{decl.name}' needs an initial value")
            if block.section == "VAR_EXTERNAL":
                glob = self.scope.globals.get(decl.name.upper())
                if glob is None:
                    self.err("E010", decl.span,
                             f"VAR_EXTERNAL '{decl.name}' has no matching VAR_GLOBAL",
                             *did_you_mean(decl.name, [g.name for g in self.scope.globals.values()]))
                elif glob.type is not T.ERROR and sym.type is not T.ERROR and \
                        not _same_type(glob.type, sym.type):
                    self.err("E020", decl.type.span,
                             f"VAR_EXTERNAL '{decl.name}' is declared {sym.type}, but the "
                             f"VAR_GLOBAL is {glob.type}", f"the global is declared at {glob.span}")
                else:
                    glob.used = True
                    if glob.constant and not block.constant:
                        self.err("E022", decl.span, f"the global '{decl.name}' is CONSTANT; "
                                 "declare it in VAR_EXTERNAL CONSTANT")

    def _check_variable_length(self, decl: A.VarDecl, t: T.Type, section: str) -> None:
        """ARRAY[*] takes its bounds from the caller's array: only a VAR_IN_OUT has one,
        and only its own dimensions can carry them (not those of an element type)."""
        s = T.strip(t)
        if _variable_length(s) and section != "VAR_IN_OUT":
            self.err("E027", decl.type.span, f"'{decl.name}' is {t}: an ARRAY[*] takes its "
                     f"bounds from the caller's array, so it can be a VAR_IN_OUT, not a {section}")
            return
        element = s.element if isinstance(s, T.ArrayType) else None
        while isinstance(element, T.ArrayType):
            if _variable_length(element):
                self.err("E027", decl.type.span, f"'{decl.name}' is {t}: only the array "
                         "passed to a VAR_IN_OUT can have `*` bounds, not its element type")
                return
            element = element.element

    def _check_location(self, decl: A.VarDecl, t: T.Type) -> None:
        loc = decl.location
        assert loc is not None
        if loc.wildcard:
            return
        s = T.strip(t)
        size = loc.size or "X"
        if isinstance(s, T.Elementary) and s.category not in ("string",):
            bits = 1 if s.category == "bool" else s.bits
            if (size == "X") != (bits == 1) or (size != "X" and _SIZE_BITS[size] != bits):
                self.err("E051", loc.span, f"{loc} addresses {_SIZE_BITS[size]} bit(s), but "
                         f"'{decl.name}' is {t} ({bits} bit{'s' if bits != 1 else ''})")
            if size == "X" and (len(loc.address) != 2 or loc.address[1] > 7):
                self.err("E051", loc.span, f"a bit address is written %{loc.area}X<byte>.<bit> "
                         "with bit 0..7")
        elif t is not T.ERROR and not isinstance(s, (T.ArrayType, T.StructType)):
            self.err("E051", loc.span, f"a variable of type {t} cannot be located at {loc}")

    def _check_interface(self, decl: A.InterfaceDecl) -> None:
        for m in decl.methods:
            if m.body:
                self.err("E001", m.body[0].span,
                         f"interface method '{m.name}' cannot have a body")

    def _check_object_rules(self, pou: PouSymbol) -> None:
        """E016: what ABSTRACT, FINAL and IMPLEMENTS ask of a function block. A FINAL one
        is not extended and a FINAL method not overridden; ABSTRACT methods belong to
        ABSTRACT blocks; a block that is not ABSTRACT implements every method and property
        of its interfaces and every ABSTRACT method it inherits."""
        decl: A.PouDecl = pou.decl
        base = pou.base
        if base is not None and "FINAL" in _modifiers(base.decl):
            self.err("E016", decl.span, f"{base.name} is FINAL: {pou.name} cannot extend it")
        for method in pou.methods.values():
            inherited = base.method(method.name) if base is not None else None
            if inherited is not None and inherited.owner is not None and \
                    inherited.owner.kind == "FUNCTION_BLOCK" and \
                    "FINAL" in _modifiers(inherited.decl):
                self.err("E016", method.span, f"method {inherited.owner.name}.{method.name} "
                         f"is FINAL: {pou.name} cannot override it")
        if "ABSTRACT" in _modifiers(decl):
            return
        for member in (*pou.methods.values(), *pou.properties.values()):
            if "ABSTRACT" in _modifiers(member.decl):
                self.err("E016", member.decl.span, f"{member.name} is ABSTRACT, but "
                         f"{pou.name} is not", f"declare FUNCTION_BLOCK ABSTRACT {pou.name}, "
                         "or give it an implementation")
        for required, kind in self._required_members(pou):
            if not self._implemented(pou, required.name, kind):
                where = required.owner.name if required.owner is not None else "?"
                self.err("E016", decl.span, f"{pou.name} does not implement the {kind} "
                         f"{where}.{required.name}",
                         f"{'declare' if kind == 'method' else 'add'} {kind.upper()} "
                         f"{required.name} in {pou.name}, or make it ABSTRACT")

    def _required_members(self, pou: PouSymbol) -> list[tuple[Any, str]]:
        """The methods and properties `pou` must implement: those of every interface it
        or a base implements (interfaces they extend included), and the ABSTRACT methods
        and properties of its bases."""
        required: list[tuple[Any, str]] = []
        seen: set[int] = set()
        stack: list[PouSymbol] = []
        fb: Optional[PouSymbol] = pou
        while fb is not None:
            stack.extend(fb.interfaces)
            if fb is not pou and "ABSTRACT" in _modifiers(fb.decl):
                required += [(m, "method") for m in fb.methods.values()
                             if "ABSTRACT" in _modifiers(m.decl)]
                required += [(p, "property") for p in fb.properties.values()
                             if "ABSTRACT" in _modifiers(p.decl)]
            fb = fb.base
        while stack:
            interface = stack.pop()
            if id(interface) in seen:
                continue
            seen.add(id(interface))
            required += [(m, "method") for m in interface.methods.values()]
            required += [(p, "property") for p in interface.properties.values()]
            stack.extend(interface.interfaces)
        return required

    @staticmethod
    def _implemented(pou: PouSymbol, name: str, kind: str) -> bool:
        """Whether `pou` or a base FB has a method (property) `name` that is not ABSTRACT."""
        key = name.upper()
        fb: Optional[PouSymbol] = pou
        while fb is not None:
            found = (fb.methods if kind == "method" else fb.properties).get(key)
            if found is not None and "ABSTRACT" not in _modifiers(found.decl):
                return True
            fb = fb.base
        return False

    def _check_pou(self, pou: PouSymbol) -> None:
        decl: A.PouDecl = pou.decl
        fb = pou if pou.kind == "FUNCTION_BLOCK" else None
        if fb is not None:
            self._check_object_rules(pou)
        ctx = Context(pou, fb, in_function=pou.kind == "FUNCTION")
        if pou.kind == "FUNCTION":
            ctx.result_name, ctx.result_type = pou.name.upper(), pou.return_type
        for block in decl.var_blocks:
            self._check_var_block(block, ctx, pou.vars)
        for method in decl.methods:
            msym = pou.methods.get(method.name.upper())
            if msym is None or msym.decl is not method:
                continue
            mctx = Context(msym, fb if fb is not None else None, msym.name.upper(), msym.return_type)
            for block in method.var_blocks:
                self._check_var_block(block, mctx, msym.vars)
            self._body(method.body, mctx)
            self._warn_unused(msym)
        for prop in decl.properties:
            psym = pou.properties.get(prop.name.upper())
            if psym is None or psym.decl is not prop:
                continue
            for holder in psym.accessors.values():
                actx = Context(holder, fb, prop.name.upper(), psym.type)
                for block in holder.decl.var_blocks:
                    self._check_var_block(block, actx, holder.vars)
                self._body(holder.decl.body, actx)
        for action in decl.actions:
            self._body(action.body, Context(pou, fb, in_function=ctx.in_function))
        self._body(decl.body, ctx)
        self._warn_unused(pou)

    def _warn_unused(self, pou: PouSymbol) -> None:
        for v in pou.vars.values():
            if not v.used and v.section in ("VAR", "VAR_TEMP", "VAR_STAT", "VAR_INST") \
                    and pou.kind != "PROGRAM" and v.decl is not None and v.decl.location is None:
                self.diags.append(warning("W002", v.span, f"variable '{v.name}' is never used"))
            elif not v.used and pou.kind == "PROGRAM" and v.section in ("VAR", "VAR_TEMP") \
                    and v.decl is not None and v.decl.location is None:
                self.diags.append(warning("W002", v.span, f"variable '{v.name}' is never used"))

    # ---------------------------------------------------------------- initial values

    def _check_fb_init_arguments(self, sym: VarSymbol, ctx: Context) -> None:
        """Check `c : FB_X(name := value, ...)`: arguments of the FB_init of FB_X, which
        runs when the instance is created."""
        values = fb_init_arguments(sym)
        fb = T.strip(sym.type).pou
        fb_init = fb.method("FB_INIT")
        if fb_init is None:
            self.err("E030", sym.decl.type.span, f"{fb.name} has no FB_init method to take "
                     "the arguments in parentheses")
            return
        for v in values:
            if v.value is None:
                self.err("E033", v.span, f"give the inputs of {fb.name}.FB_init by name: "
                         f"{v.name} := value")
        self._check_args(fb_init, tuple(A.Argument(v.name, v.value, span=v.span)
                                        for v in values if v.value is not None),
                         sym.decl.type.span, ctx, is_function=False)

    def _initializer(self, t: T.Type, init: Any, ctx: Context) -> None:
        if t is T.ERROR:
            if isinstance(init, A.Expr):
                self.expr(init, ctx)
            return
        target = _through_reference(t)
        if isinstance(init, A.ArrayInit):
            if not isinstance(target, T.ArrayType):
                self.err("E020", init.span, f"an array initialiser cannot initialise {_a(t)}")
                return
            self._array_init(target, init, ctx)
        elif isinstance(init, A.StructInit):
            if isinstance(target, T.StructType):
                for f in init.fields:
                    m = target.member(f.name)
                    if m is None:
                        self.err("E014", f.span, f"{target.name} has no member '{f.name}'",
                                 *did_you_mean(f.name, [x.name for x in target.members.values()]))
                    else:
                        self._initializer(m.type, f.value, ctx)
            elif isinstance(target, T.PouInstanceType):
                for f in init.fields:
                    v = target.pou.var(f.name)
                    if v is None or v.section not in ("VAR_INPUT", "VAR_OUTPUT", "VAR"):
                        self.err("E014", f.span, f"{target.pou.name} has no input '{f.name}'")
                    else:
                        self._initializer(v.type, f.value, ctx)
            else:
                self.err("E020", init.span, f"a structured initialiser cannot initialise {_a(t)}")
        else:
            source = self.expr(init, ctx, target)
            self.assignable(target, source, init)

    def _array_init(self, t: T.ArrayType, init: A.ArrayInit, ctx: Context) -> None:
        size = 1
        for lo, hi in t.dims:
            size *= (hi - lo + 1) if lo is not None else 1
        count = 0
        for element in init.elements:
            if isinstance(element, A.RepeatedInit):
                count += element.count
                if element.value is not None:
                    self._array_element_init(t, element.value, ctx)
            else:
                count += 1
                self._array_element_init(t, element, ctx)
        nested = len(t.dims) > 1 and all(isinstance(e, A.ArrayInit) for e in init.elements)
        if nested:
            lo, hi = t.dims[0]
            size = hi - lo + 1 if lo is not None else count
        if count > size and all(lo is not None for lo, _ in t.dims):
            what = "rows" if nested else "initial values"
            self.err("E027", init.span, f"{count} {what} for an array of {size} "
                     f"{'rows' if nested else 'elements'}")

    def _array_element_init(self, t: T.ArrayType, value: Any, ctx: Context) -> None:
        # Multi-dimensional arrays accept flat lists and lists of rows.
        if isinstance(value, A.ArrayInit) and len(t.dims) > 1:
            self._array_init(T.ArrayType(t.dims[1:], t.element), value, ctx)
        else:
            self._initializer(t.element, value, ctx)

    # ---------------------------------------------------------------- configuration

    def _check_config(self, cfg: A.ConfigDecl) -> None:
        ctx = Context(_GLOBAL_POU, None)
        for block in cfg.var_blocks:
            self._check_var_block(block, ctx, self.scope.globals)
        task_names: dict[str, A.TaskDecl] = {}
        groups = [(cfg.tasks, cfg.programs)] + [(r.tasks, r.programs) for r in cfg.resources]
        for res in cfg.resources:
            for block in res.var_blocks:
                self._check_var_block(block, ctx, self.scope.globals)
        for tasks, _ in groups:
            for task in tasks:
                key = task.name.upper()
                if key in task_names:
                    self.err("E013", task.span, f"duplicate task '{task.name}'",
                             f"first declared at {task_names[key].span}")
                    continue
                task_names[key] = task
                self._check_task(task, ctx)
        instances: dict[str, A.ProgramConfig] = {}
        for tasks, programs in groups:
            for prog in programs:
                key = prog.name.upper()
                if key in instances:
                    self.err("E013", prog.span, f"duplicate program instance '{prog.name}'",
                             f"first declared at {instances[key].span}")
                instances[key] = prog
                if prog.task is not None and prog.task.upper() not in task_names:
                    self.err("E050", prog.span, f"unknown task '{prog.task}'",
                             *did_you_mean(prog.task, [t.name for t in task_names.values()]))
                pou = self.scope.pous.get(prog.type_name.upper())
                if pou is None or pou.kind != "PROGRAM":
                    what = "is not a PROGRAM" if pou is not None else "is not declared"
                    self.err("E050", prog.span, f"program type '{prog.type_name}' {what}",
                             *did_you_mean(prog.type_name, [p.name for p in self.scope.pous.values()
                                                            if p.kind == "PROGRAM"]))
                    continue
                self._check_args(pou, prog.args, prog.span, ctx, is_function=False)
        configured: set[str] = set()
        for block in cfg.var_config:
            for decl in block.decls:
                path = self._check_var_config(decl, cfg, instances, ctx)
                if path is not None:
                    configured.add(path)
        for prog in instances.values():
            pou = self.scope.pous.get(prog.type_name.upper())
            if pou is not None and pou.kind == "PROGRAM":
                self._check_wildcards_configured(pou, [prog.name], prog, configured, set())

    def _check_wildcards_configured(self, pou: PouSymbol, path: list[str],
                                    prog: A.ProgramConfig, configured: set[str],
                                    seen: set[int]) -> None:
        """Every `AT %I*`/`%Q*` variable of a program instance (and of the FB instances
        in it) needs its address from VAR_CONFIG: without one it is bound to nothing."""
        if id(pou) in seen:
            return
        for v in pou.vars.values():
            here = path + [v.name]
            location = v.decl.location if v.decl is not None else None
            if location is not None and location.wildcard and \
                    ".".join(here).upper() not in configured:
                self.err("E050", prog.span, f"'{'.'.join(here)}' is declared AT {location}; "
                         "VAR_CONFIG must give its address", f"declared at {v.span}")
            inner = T.strip(v.type)
            if isinstance(inner, T.PouInstanceType) and inner.pou.kind == "FUNCTION_BLOCK" \
                    and not inner.pou.standard:
                self._check_wildcards_configured(inner.pou, here, prog, configured,
                                                 seen | {id(pou)})

    def _check_var_config(self, decl: A.ConfigVarDecl, cfg: A.ConfigDecl,
                          instances: dict[str, A.ProgramConfig],
                          ctx: Context) -> Optional[str]:
        """`Res.Inst.var AT %QX0.1 : BOOL := TRUE;` must name a variable of a program
        instance of this configuration, with its declared type, and give an `%I*`
        variable an %I address (a `%Q*` one a %Q address). The path it configures
        (upper case, without the resource), or None."""
        path = list(decl.path)
        if len(path) > 2 and path[0].upper() in {r.name.upper() for r in cfg.resources}:
            path = path[1:]
        prog = instances.get(path[0].upper())
        pou = self.scope.pous.get(prog.type_name.upper()) if prog is not None else None
        if pou is None:
            self.err("E050", decl.span, f"VAR_CONFIG: '{path[0]}' is not a program instance "
                     f"of {cfg.name}", *did_you_mean(path[0], [p.name for p in instances.values()]))
            return
        sym: Optional[VarSymbol] = pou.var(path[1])
        for member in path[2:]:
            inner = T.strip(sym.type) if sym is not None else None
            sym = inner.pou.var(member) if isinstance(inner, T.PouInstanceType) else None
        if sym is None:
            self.err("E050", decl.span, f"VAR_CONFIG: '{'.'.join(decl.path)}' is not a variable")
            return
        declared = self.indexer.resolve(decl.type)
        if declared is not T.ERROR and not _same_type(declared, sym.type):
            self.err("E020", decl.type.span, f"VAR_CONFIG gives '{sym.name}' the type "
                     f"{declared}, but it is declared {sym.type}")
            return
        if decl.location is not None:
            self._check_location(A.VarDecl(sym.name, decl.type, None, decl.location,
                                           span=decl.span), sym.type)
            declared_at = sym.decl.location if sym.decl is not None else None
            if declared_at is not None and declared_at.wildcard and \
                    declared_at.area != decl.location.area:
                self.err("E050", decl.location.span, f"VAR_CONFIG gives '{sym.name}', declared "
                         f"AT {declared_at}, the address {decl.location}; it needs a "
                         f"%{declared_at.area} address")
        if decl.init is not None:
            self._initializer(sym.type, decl.init, ctx)
        return ".".join(path).upper()

    def _check_task(self, task: A.TaskDecl, ctx: Context) -> None:
        allowed = {"INTERVAL": T.TIME, "PRIORITY": T.UDINT, "SINGLE": T.BOOL}
        for key, value in task.settings:
            want = allowed.get(key)
            if want is None:
                self.err("E050", value.span, f"unknown task setting '{key}'",
                         "a TASK takes INTERVAL, PRIORITY and SINGLE")
                continue
            got = self.expr(value, ctx, want)
            if key == "PRIORITY":
                if not (isinstance(got, T.IntLiteralType) or (isinstance(T.strip(got), T.Elementary)
                                                               and T.strip(got).is_integer)):
                    self.err("E050", value.span, f"PRIORITY must be an integer, not {got}")
            elif key == "INTERVAL" and not (T.strip(got) in (T.TIME, T.ELEMENTARY["LTIME"])
                                            or got is T.ERROR):
                self.err("E050", value.span, f"INTERVAL must be a TIME, not {got}")
            elif key == "INTERVAL" and got is not T.ERROR:
                self._check_interval(task, value)
            elif key == "SINGLE":
                self.assignable(T.BOOL, got, value)
        if task.setting("INTERVAL") is None and task.setting("SINGLE") is None:
            self.err("E050", task.span, f"task '{task.name}' needs INTERVAL (cyclic) or "
                     "SINGLE (event)")

    def _check_interval(self, task: A.TaskDecl, value: A.Expr) -> None:
        """A task's INTERVAL is a constant duration longer than zero (a TIME literal or a
        CONSTANT holding one): the runtime schedules the task by it."""
        literal = value
        sym = self.symbols.get(id(value))
        if isinstance(sym, VarSymbol):
            literal = sym.decl.init if sym.constant and sym.decl is not None else None
        if not isinstance(literal, A.DurationLiteral):
            self.err("E050", value.span, f"the INTERVAL of task '{task.name}' must be a "
                     "constant TIME (a literal such as T#10ms, or a CONSTANT)")
        elif L.duration_ns(literal.text) <= 0:
            self.err("E050", value.span, f"the INTERVAL of task '{task.name}' must be longer "
                     f"than zero, not {literal.text}")

    # ---------------------------------------------------------------- statements

    def _body(self, stmts: tuple[A.Stmt, ...], ctx: Context) -> None:
        rules = self._stmt_rules
        ended: Optional[A.Stmt] = None
        for s in stmts:
            if ended is not None:
                self.diags.append(warning("W001", s.span, "this statement is never executed",
                                          f"it follows {type(ended).__name__.upper()} at {ended.span}"))
                ended = None
            rules[type(s)](s, ctx)
            if isinstance(s, (A.Return, A.Exit, A.Continue)):
                ended = s

    def _assign(self, s: A.Assign, ctx: Context) -> None:
        target = self.target(s.target, ctx)
        if s.op == "REF=":
            sym = self.symbols.get(id(s.target))
            t = getattr(sym, "type", target)
            if not (isinstance(t, T.PointerType) and t.kind in ("REFERENCE", "REF_TO")) and \
                    target is not T.ERROR:
                self.err("E020", s.target.span, f"REF= needs a REFERENCE TO variable, not {target}")
                self.expr(s.value, ctx)
                return
            source = self.expr(s.value, ctx)
            if target is not T.ERROR and source is not T.ERROR and \
                    not _refers_as(source, t.target) and not (
                        isinstance(source, T.PointerType) and _refers_as(source.target, t.target)):
                self.err("E020", s.value.span, f"REF= binds {_a(t.target)}, not {_a(source)}")
            return
        if s.op in ("S=", "R="):
            if T.strip(target) is not T.BOOL and target is not T.ERROR:
                self.err("E020", s.target.span, f"{s.op} sets or resets a BOOL, not {_a(target)}")
            self.assignable(T.BOOL, self.expr(s.value, ctx, T.BOOL), s.value)
            return
        source = self.expr(s.value, ctx, _through_reference(target))
        if s.op == "?=":
            return
        self.assignable(_through_reference(target), source, s.value)

    def _call_stmt(self, s: A.CallStmt, ctx: Context) -> None:
        self.call(s.call, ctx, statement=True)

    def _condition(self, cond: A.Expr, ctx: Context, what: str) -> None:
        t = self.expr(cond, ctx, T.BOOL)
        if T.strip(t) is not T.BOOL and t is not T.ERROR:
            self.err("E024", cond.span, f"the condition of {what} must be BOOL, not {t}")

    def _if(self, s: A.If, ctx: Context) -> None:
        for i, branch in enumerate(s.branches):
            self._condition(branch.condition, ctx, "IF" if i == 0 else "ELSIF")
            self._body(branch.body, ctx)
        if s.else_body is not None:
            self._body(s.else_body, ctx)

    def _case(self, s: A.Case, ctx: Context) -> None:
        sel = self.expr(s.selector, ctx)
        sel_s = T.strip(sel)
        if sel is not T.ERROR and not isinstance(sel_s, (T.EnumType, T.IntLiteralType)) and not (
                isinstance(sel_s, T.Elementary) and sel_s.is_integral):
            self.err("E026", s.selector.span, f"a CASE selector must be an integer or an "
                     f"enumeration, not {sel}")
            sel = T.ERROR
        seen: list[tuple[int, int, A.Node]] = []   # (low, high, label) of earlier labels
        for branch in s.branches:
            for label in branch.labels:
                parts = (label.low, label.high) if isinstance(label, A.CaseRange) else (label,)
                values = [self._case_label(p, sel, ctx) for p in parts]
                if None in values:
                    continue
                low, high = values[0], values[-1]
                if low > high:
                    self.err("E026", label.span, f"empty range {low}..{high}")
                    continue
                clash = next((node for lo, hi, node in seen if lo <= high and low <= hi), None)
                if clash is not None:
                    shown = str(low) if low == high else f"{low}..{high}"
                    self.diags.append(warning("W004", label.span,
                                              f"CASE label {shown} overlaps an earlier label",
                                              f"the earlier label is at {clash.span}; only the "
                                              "first matching branch runs"))
                seen.append((low, high, label))
            self._body(branch.body, ctx)
        if s.else_body is not None:
            self._body(s.else_body, ctx)

    def _case_label(self, label: A.Expr, sel: T.Type, ctx: Context) -> Optional[int]:
        t = self.expr(label, ctx, sel if sel is not T.ERROR else None)
        if sel is T.ERROR or t is T.ERROR:
            return None
        value = const_int(label, lambda e: self._enum_or_const(e, ctx))
        if value is None:
            self.err("E026", label.span, "a CASE label must be a constant")
            return None
        sel_s = T.strip(sel)
        if isinstance(sel_s, T.EnumType):
            if not (isinstance(t, T.EnumType) and t is sel_s):
                self.err("E026", label.span, f"CASE label of type {t} for a selector of type {sel}")
        elif isinstance(T.strip(t), T.EnumType) or not (
                isinstance(t, T.IntLiteralType) or (isinstance(T.strip(t), T.Elementary)
                                                    and T.strip(t).is_integral)):
            self.err("E026", label.span, f"CASE label of type {t} for a selector of type {sel}")
        elif isinstance(t, T.IntLiteralType) and not T.fits(value, sel_s):
            self.err("E026", label.span, f"CASE label {value} is outside the range of {sel}")
        return value

    def _enum_or_const(self, e: A.Expr, ctx: Context) -> Optional[int]:
        sym = self.symbols.get(id(e))
        if isinstance(sym, tuple) and len(sym) == 2 and isinstance(sym[0], T.EnumType):
            return sym[0].values[sym[1]][1]
        if isinstance(sym, VarSymbol):
            return self.indexer.constant_of(sym)
        return None

    def _for(self, s: A.For, ctx: Context) -> None:
        name = s.var.name
        var = self._lookup_var(name, ctx)
        counter_type: T.Type = T.ERROR
        span = s.var.span
        if var is None:
            self.err("E010", span, f"unknown FOR counter '{name}'",
                     *did_you_mean(name, self._visible_names(ctx)))
        else:
            var.used = True
            self.symbols[id(s.var)] = var
            self.types[id(s.var)] = var.type
            counter_type = var.type
            st = T.strip(counter_type)
            if not (isinstance(st, T.Elementary) and st.is_integral) and counter_type is not T.ERROR:
                self.err("E025", span, f"the FOR counter '{name}' must be an integer variable, "
                         f"not {counter_type}")
                counter_type = T.ERROR
            elif var.constant:
                self.err("E022", span, f"the FOR counter '{name}' is a CONSTANT")
            elif var.section == "VAR_INPUT" and ctx.in_function and var.owner is ctx.pou:
                self.err("E023", span, f"the FOR counter '{name}' is a VAR_INPUT of function "
                         f"{ctx.pou.name}, which cannot be assigned")
        for part in (s.start, s.end, s.step):
            if part is not None:
                t = self.expr(part, ctx, counter_type if counter_type is not T.ERROR else None)
                if counter_type is not T.ERROR:
                    self.assignable(counter_type, t, part)
        ctx.loops += 1
        self._body(s.body, ctx)
        ctx.loops -= 1

    def _while(self, s: A.While, ctx: Context) -> None:
        self._condition(s.condition, ctx, "WHILE")
        ctx.loops += 1
        self._body(s.body, ctx)
        ctx.loops -= 1

    def _repeat(self, s: A.Repeat, ctx: Context) -> None:
        ctx.loops += 1
        self._body(s.body, ctx)
        ctx.loops -= 1
        self._condition(s.condition, ctx, "UNTIL")

    def _exit(self, s: A.Exit, ctx: Context) -> None:
        if ctx.loops == 0:
            self.err("E040", s.span, "EXIT outside a loop")

    def _continue(self, s: A.Continue, ctx: Context) -> None:
        if ctx.loops == 0:
            self.err("E041", s.span, "CONTINUE outside a loop")

    # ---------------------------------------------------------------- assignment rules

    def assignable(self, target: T.Type, source: T.Type, expr: A.Node) -> bool:
        """Check that a value of type `source` may be stored in `target`; report if not."""
        if target is T.ERROR or source is T.ERROR:
            return True
        t, s = T.strip(target), T.strip(source)
        if _variable_length(t) or _variable_length(s):
            self.err("E020", expr.span, f"type mismatch: {_a(t if _variable_length(t) else s)} "
                     "is not assigned as a whole (its size is the caller's array's)",
                     "copy the elements in a FOR loop from LOWER_BOUND to UPPER_BOUND")
            return False
        if isinstance(s, T.IntLiteralType) and T.is_nullable(t):
            if s.value == 0:
                return True          # the null pointer or interface
            self.err("E020", expr.span, f"type mismatch: only 0, the null reference, can "
                     f"be assigned to {_a(target)} as a number")
            return False
        if isinstance(s, T.IntLiteralType):
            if isinstance(t, T.Elementary) and t.category == "real":
                return True
            if isinstance(t, T.Elementary) and t.is_integral or isinstance(target, T.SubrangeType):
                if s.value is not None and not T.fits(s.value, target):
                    self.err("E027", expr.span, f"the constant {s.value} does not fit in {target}",
                             f"{target} holds {_range_text(target)}")
                    return False
                return True
        elif isinstance(s, T.RealLiteralType):
            if isinstance(t, T.Elementary) and t.category == "real":
                return True
        elif T.widens(source, target):
            return True
        elif T.codesys_accepts(source, target):
            self.diags.append(warning("W003", expr.span,
                                      f"implicit conversion from {source} to {target}",
                                      "CODESYS and TwinCAT accept it, IEC 61131-3 needs "
                                      f"{_conversion_name(source, target)}"))
            return True
        elif _same_type(source, target):
            return True
        elif isinstance(t, T.EnumType) and not t.strict and (
                isinstance(s, T.Elementary) and s.is_integral and
                (s is t.base or T.widens(source, t.base))
                or isinstance(s, T.IntLiteralType) and s.value is not None and
                T.fits(s.value, t.base)):
            self.diags.append(warning("W003", expr.span,
                                      f"implicit conversion from {source} to the enumeration "
                                      f"{t.name}", "CODESYS and TwinCAT accept it unless the "
                                      "type has {attribute 'strict'}; IEC 61131-3 allows "
                                      "only the enumeration's own values here"))
            return True
        elif isinstance(s, T.EnumType) and not s.strict and isinstance(t, T.Elementary) and \
                t.is_integral and (t is s.base or T.widens(s.base, target)):
            self.diags.append(warning("W003", expr.span,
                                      f"implicit conversion from the enumeration {s.name} to "
                                      f"{target}", "CODESYS and TwinCAT accept it unless the "
                                      "type has {attribute 'strict'}; IEC 61131-3 needs "
                                      f"TO_{T.strip(target).name}"))
            return True
        elif isinstance(t, T.PointerType) and isinstance(s, T.PointerType) and (
                _refers_as(s.target, t.target) or isinstance(t.target, T.ErrorType)):
            return True
        note = ()
        if isinstance(t, T.Elementary) and isinstance(s, T.Elementary) and s.is_numeric and t.is_numeric:
            note = (f"convert explicitly with {_conversion_name(source, target)}",)
        elif isinstance(s, T.EnumType) and isinstance(t, T.Elementary) and t.is_integral:
            why = "it has {attribute 'strict'}" if s.strict else f"its base type is {s.base}"
            note = (f"{s.name} converts to {target} only explicitly ({why}): "
                    f"TO_{t.name}(...)",)
        self.err("E020", expr.span, f"type mismatch: cannot assign {_a(source)} to {_a(target)}", *note)
        return False

    def target(self, e: A.Expr, ctx: Context) -> T.Type:
        """Type an assignment target and check that it may be written."""
        if type(e) is A.Name and self._lookup_var(e.name, ctx) is None and \
                e.name.upper() != ctx.result_name:
            pou = self.scope.pous.get(e.name.upper())
            enums = self.scope.enum_values.get(e.name.upper())
            if pou is not None or enums:
                what = _describe_symbol(pou) if pou is not None else \
                    f"a value of the enumeration {enums[0].name}"
                self.err("E028", e.span, f"'{e.name}' is {what}, not a variable; it cannot "
                         "be assigned")
                return T.ERROR
        t = self.expr(e, ctx)
        if t is T.ERROR:
            return t
        self._check_writable(e, ctx)
        return t

    def _check_writable(self, e: A.Expr, ctx: Context) -> None:
        sym = self.symbols.get(id(e))
        if isinstance(e, A.Name):
            if isinstance(sym, VarSymbol):
                if sym.constant:
                    self.err("E022", e.span, f"'{e.name}' is a CONSTANT")
                elif sym.section == "VAR_INPUT" and ctx.in_function and sym.owner is ctx.pou \
                        and not _is_reference_variable(sym):      # `r := v` writes the referent
                    self.err("E023", e.span, f"'{e.name}' is a VAR_INPUT of function "
                             f"{ctx.pou.name} and cannot be assigned")
            elif isinstance(sym, PropertySymbol):
                if not sym.writable:
                    self.err("E023", e.span, f"property '{sym.name}' has no SET")
            elif not isinstance(sym, ResultValue):
                self.err("E028", e.span, f"'{e.name}' is not a variable and cannot be assigned",
                         *( (f"it is {_describe_symbol(sym)}",) if sym is not None else ()))
        elif isinstance(e, A.Member):
            if isinstance(sym, VarSymbol):
                inside = self._inside(e.base, ctx)
                if sym.section == "VAR_OUTPUT" and not inside and sym.owner is not None \
                        and sym.owner.kind == "FUNCTION_BLOCK":
                    self.err("E023", e.span, f"'{sym.name}' is an output of {sym.owner.name}; "
                             "only the block itself writes it")
                elif sym.constant:
                    self.err("E022", e.span, f"'{sym.name}' is a CONSTANT")
                else:
                    self._check_base_writable(e.base, ctx)
            elif isinstance(sym, PropertySymbol):
                if not sym.writable:
                    self.err("E023", e.span, f"property '{sym.name}' has no SET")
            elif sym is not None and not isinstance(sym, T.Member):
                self.err("E028", e.span, f"'{e.name}' cannot be assigned")
            else:
                self._check_base_writable(e.base, ctx)
        elif isinstance(e, (A.Index, A.BitAccess)):
            self._check_base_writable(e.base, ctx)
        elif not isinstance(e, A.Deref):   # writing through a pointer is always allowed
            self.err("E028", e.span, "this expression cannot be assigned")

    def _check_base_writable(self, base: A.Expr, ctx: Context) -> None:
        t = self.types.get(id(base))
        if isinstance(t, T.PointerType) or isinstance(base, A.Deref) or \
                _is_reference_variable(self.symbols.get(id(base))):
            return      # what a pointer or a REFERENCE TO input reaches is not the input
        self._check_writable(base, ctx)

    def _inside(self, base: A.Expr, ctx: Context) -> bool:
        """True when `base` is the current FB instance (THIS^ or SUPER^)."""
        return isinstance(base, A.Deref) and isinstance(base.base, (A.This, A.Super))

    # ---------------------------------------------------------------- expressions

    def expr(self, e: A.Expr, ctx: Context, expected: Optional[T.Type] = None) -> T.Type:
        """The type of `e` (recorded in the side table); `expected` only disambiguates
        unqualified enum values. A REFERENCE TO T is used as the T it refers to."""
        t = self._expr_rules[type(e)](e, ctx, expected)
        if isinstance(t, T.PointerType) and t.kind == "REFERENCE":
            t = t.target
        self.types[id(e)] = t
        return t

    def _int_literal(self, e: A.IntegerLiteral, ctx: Context, expected: Any) -> T.Type:
        value = L.integer_value(e.text)
        if e.type_name is None:
            if not (-(1 << 63) <= value < (1 << 64)):
                self.err("E007", e.span, f"the integer {value} is too large for any type (LINT/ULINT)")
                return T.ERROR
            return T.IntLiteralType(value)
        t = T.ELEMENTARY.get(e.type_name.upper())
        if t is None or not (t.is_integral or t.category in ("bool", "real")):
            self.err("E007", e.span, f"'{e.type_name}#' cannot prefix an integer literal")
            return T.ERROR
        if t.category == "real":
            return t
        if not T.fits(value, t):
            self.err("E007", e.span, f"{value} is out of range for {t} ({_range_text(t)})")
            return T.ERROR
        return t

    def _real_literal(self, e: A.RealLiteral, ctx: Context, expected: Any) -> T.Type:
        value = L.real_value(e.text)
        if value in (float("inf"), float("-inf")):
            self.err("E007", e.span, f"{e.text} is too large for LREAL")
            return T.ERROR
        if e.type_name is None:
            return T.REAL_LITERAL
        t = T.ELEMENTARY.get(e.type_name.upper())
        if t is None or t.category != "real":
            self.err("E007", e.span, f"'{e.type_name}#' cannot prefix a real literal")
            return T.ERROR
        if t is T.REAL and abs(value) > 3.4028234663852886e38:
            self.err("E007", e.span, f"{e.text} is too large for REAL")
            return T.ERROR
        return t

    def _bool_literal(self, e: A.BoolLiteral, ctx: Context, expected: Any) -> T.Type:
        if e.type_name is not None and e.type_name.upper() != "BOOL":
            self.err("E007", e.span, f"'{e.type_name}#' cannot prefix TRUE/FALSE")
        return T.BOOL

    def _string_literal(self, e: A.StringLiteral, ctx: Context, expected: Any) -> T.Type:
        if e.type_name is not None:
            prefix = e.type_name.upper()
            want_wide = prefix in ("WSTRING", "WCHAR")
            if prefix not in ("STRING", "WSTRING", "CHAR", "WCHAR") or want_wide != e.wide and prefix in ("STRING", "WSTRING"):
                self.err("E007", e.span, f"'{e.type_name}#' cannot prefix this string literal")
                return T.ERROR
            if prefix in ("CHAR", "WCHAR"):
                if len(L.string_value(e.text)) != 1:
                    self.err("E007", e.span, f"a {prefix} literal holds exactly one character")
                return T.ELEMENTARY[prefix]
        return T.WSTRING if e.wide else T.STRING

    def _duration_literal(self, e: A.DurationLiteral, ctx: Context, expected: Any) -> T.Type:
        try:
            L.duration_value(e.text)
        except L.LiteralError as exc:
            self.err("E007", e.span, str(exc))
        return T.ELEMENTARY[L.duration_kind(e.text)]

    def _datetime_literal(self, e: A.DateTimeLiteral, ctx: Context, expected: Any) -> T.Type:
        return T.ELEMENTARY[L.datetime_kind(e.text)]

    def _enum_literal(self, e: A.EnumLiteral, ctx: Context, expected: Any) -> T.Type:
        t = self.scope.types.get(e.type_name.upper())
        if not isinstance(t, T.EnumType):
            self.err("E011", e.span, f"unknown enumeration '{e.type_name}'",
                     *did_you_mean(e.type_name, [x.name for x in self.scope.types.values()
                                                 if isinstance(x, T.EnumType)]))
            return T.ERROR
        key = e.member.upper()
        if key not in t.values:
            self.err("E010", e.span, f"{t.name} has no value '{e.member}'",
                     *did_you_mean(e.member, [v[0] for v in t.values.values()]))
            return T.ERROR
        self.symbols[id(e)] = (t, key)
        return t

    def _lookup_var(self, name: str, ctx: Context) -> Optional[VarSymbol]:
        key = name.upper()
        pou: Optional[PouSymbol] = ctx.pou
        while pou is not None:
            v = pou.var(key)
            if v is not None:
                return v
            pou = pou.owner
        return self.scope.globals.get(key)

    def _visible_names(self, ctx: Context) -> list[str]:
        names: list[str] = []
        pou: Optional[PouSymbol] = ctx.pou
        while pou is not None:
            p: Optional[PouSymbol] = pou
            while p is not None:
                names += [v.name for v in p.vars.values()]
                p = p.base
            pou = pou.owner
        names += [g.name for g in self.scope.globals.values() if not is_direct_address(g)]
        names += [v[0] for enum_list in self.scope.enum_values.values() for v in
                  (enum_list[0].values[k] for k in enum_list[0].values)]
        return names

    def _direct_address(self, e: A.DirectAddress, ctx: Context, expected: Any) -> T.Type:
        """`%IX0.1`, `%QW2` in a statement: the variable the indexer declared for it."""
        location = e.location
        if location.wildcard:
            self.err("E051", e.span, f"{location} in a statement needs a full address "
                     "(`%I*` and `%Q*` are only for declarations that VAR_CONFIG maps)")
            return T.ERROR
        if location.size == "X" and (len(location.address) != 2 or location.address[1] > 7):
            self.err("E051", e.span, f"a bit address is written %{location.area}X<byte>.<bit> "
                     "with bit 0..7")
            return T.ERROR
        if location.size != "X" and len(location.address) != 1:
            self.err("E051", e.span, f"%{location.area}{location.size} takes one number, the "
                     f"byte offset, not {'.'.join(map(str, location.address))}")
            return T.ERROR
        return self._name(e, ctx, expected)

    def _qualified_name(self, e: A.QualifiedName, ctx: Context, expected: Any) -> T.Type:
        """`GVL_Main.x`: the global `x` of the global variable list `GVL_Main`."""
        namespace = e.namespace.upper()
        sym = self.scope.globals.get(f"{namespace}.{e.name.upper()}") or \
            self.scope.globals.get(e.name.upper())
        if sym is None or sym.namespace != namespace:
            members = [v.name.rsplit(".", 1)[-1] for v in self.scope.globals.values()
                       if v.namespace == namespace]
            self.err("E010", e.span, f"the global variable list {e.namespace} has no "
                     f"variable '{e.name}'", *did_you_mean(e.name, members))
            return T.ERROR
        sym.used = True
        self.symbols[id(e)] = sym
        return sym.type

    def _name(self, e: A.Name, ctx: Context, expected: Optional[T.Type]) -> T.Type:
        key = e.name.upper()
        var = self._lookup_var(key, ctx)
        if var is not None:
            var.used = True
            self.symbols[id(e)] = var
            return var.type
        if key == ctx.result_name:
            self.symbols[id(e)] = ResultValue(ctx.pou.name, ctx.result_type)
            return ctx.result_type
        prop = ctx.fb.property(key) if ctx.fb is not None else None
        if prop is not None:
            self.symbols[id(e)] = prop
            return prop.type
        enums = self.scope.enum_values.get(key)
        if enums:
            chosen = enums[0]
            if len(enums) > 1:
                exp = T.strip(expected) if expected is not None else None
                matching = [x for x in enums if x is exp]
                if not matching:
                    self.err("E010", e.span, f"'{e.name}' is a value of several enumerations "
                             f"({', '.join(x.name for x in enums)}); qualify it as "
                             f"{enums[0].name}#{e.name}")
                    return T.ERROR
                chosen = matching[0]
            self.symbols[id(e)] = (chosen, key)
            return chosen
        pou = self.scope.pous.get(key)
        if pou is not None:
            self.symbols[id(e)] = pou
            if pou.kind == "PROGRAM":
                return T.PouInstanceType(pou)
            self.err("E015", e.span, f"{_describe_symbol(pou)} cannot be used as a value",
                     "call it with (...)" if pou.kind == "FUNCTION" else
                     "declare an instance of it")
            return T.ERROR
        if stdlib.STANDARD_FUNCTIONS.get(key) or stdlib.conversion(key):
            self.err("E015", e.span, f"the standard function {e.name} must be called with (...)")
            return T.ERROR
        if key in self.scope.types or key in T.ELEMENTARY:
            self.err("E015", e.span, f"'{e.name}' is a type, not a value")
            return T.ERROR
        qualified = [v.name for v in self.scope.globals.values()
                     if v.qualified_only and v.name.rsplit(".", 1)[-1].upper() == key]
        if qualified:
            self.err("E010", e.span, f"unknown identifier '{e.name}'", f"the global "
                     f"variable list {qualified[0].split('.')[0]} is {{attribute "
                     f"'qualified_only'}}: write {' or '.join(qualified)}")
            return T.ERROR
        self.err("E010", e.span, f"unknown identifier '{e.name}'",
                 *did_you_mean(e.name, self._visible_names(ctx)))
        return T.ERROR

    def _this(self, e: A.This, ctx: Context, expected: Any) -> T.Type:
        if ctx.fb is None:
            self.err("E010", e.span, "THIS is only defined inside a FUNCTION_BLOCK")
            return T.ERROR
        return T.PointerType("POINTER", T.PouInstanceType(ctx.fb))

    def _super(self, e: A.Super, ctx: Context, expected: Any) -> T.Type:
        if ctx.fb is None or ctx.fb.base is None:
            self.err("E010", e.span, "SUPER needs a FUNCTION_BLOCK that EXTENDS another")
            return T.ERROR
        return T.PointerType("POINTER", T.PouInstanceType(ctx.fb.base))

    def _member(self, e: A.Member, ctx: Context, expected: Any) -> T.Type:
        # `Color.Red`: a qualified enumeration value.
        if isinstance(e.base, A.Name) and self._lookup_var(e.base.name, ctx) is None:
            enum = self.scope.types.get(e.base.name.upper())
            if isinstance(enum, T.EnumType):
                key = e.name.upper()
                if key not in enum.values:
                    self.err("E014", e.span, f"{enum.name} has no value '{e.name}'",
                             *did_you_mean(e.name, [v[0] for v in enum.values.values()]))
                    return T.ERROR
                self.symbols[id(e)] = (enum, key)
                self.types[id(e.base)] = enum
                return enum
        base = self.expr(e.base, ctx)
        if base is T.ERROR:
            return T.ERROR
        b = _through_reference(T.strip(base))
        if isinstance(b, T.StructType):
            m = b.member(e.name)
            if m is None:
                self.err("E014", e.span, f"{b.name} has no member '{e.name}'",
                         *did_you_mean(e.name, [x.name for x in b.members.values()]))
                return T.ERROR
            self.symbols[id(e)] = m
            return m.type
        if isinstance(b, T.PouInstanceType):
            return self._pou_member(e, b.pou, ctx, self._inside(e.base, ctx))
        if isinstance(b, T.PointerType):
            self.err("E014", e.span, f"'{_text(e.base)}' is {_a(base)}; dereference it with ^ "
                     f"before '.{e.name}'")
            return T.ERROR
        self.err("E014", e.span, f"{_a(base, True)} has no members ('.{e.name}')")
        return T.ERROR

    def _pou_member(self, e: A.Member, pou: PouSymbol, ctx: Context, inside: bool) -> T.Type:
        v = pou.var(e.name)
        inside = inside or (ctx.fb is not None and ctx.fb.derives_from(pou) and inside)
        if v is not None and (inside or pou.kind == "PROGRAM" or v.section in
                              ("VAR_INPUT", "VAR_OUTPUT", "VAR_IN_OUT")):
            v.used = True
            self.symbols[id(e)] = v
            return v.type
        prop = pou.property(e.name)
        if prop is not None:
            self._check_access(e, prop.decl, prop.owner, ctx)
            self.symbols[id(e)] = prop
            return prop.type
        method = pou.method(e.name)
        if method is not None:
            self._check_access(e, method.decl, method.owner, ctx)
            self.symbols[id(e)] = method
            return T.VOID
        if e.name.upper() in pou.actions:
            self.symbols[id(e)] = ActionRef(pou, pou.actions[e.name.upper()])
            return T.VOID
        if v is not None:
            self.err("E014", e.span, f"'{e.name}' is internal to {pou.name}",
                     "from outside only inputs, outputs, methods and properties are visible")
            return T.ERROR
        self.err("E014", e.span, f"{pou.name} has no member '{e.name}'",
                 *did_you_mean(e.name, pou.member_names()))
        return T.ERROR

    def _check_access(self, e: A.Member, decl: Any, owner: Optional[PouSymbol],
                      ctx: Context) -> None:
        """E014 for a PRIVATE method or property used outside its FB, or a PROTECTED one
        outside its FB and the FBs that extend it (INTERNAL and PUBLIC are visible)."""
        modifiers = {m.upper() for m in getattr(decl, "modifiers", ())}
        if owner is None or not modifiers & {"PRIVATE", "PROTECTED"}:
            return
        here = ctx.fb
        if "PRIVATE" in modifiers and here is not owner:
            self.err("E014", e.span, f"'{e.name}' is PRIVATE to {owner.name}",
                     "only the function block's own code may use it")
        elif "PROTECTED" in modifiers and not (here is not None and here.derives_from(owner)):
            self.err("E014", e.span, f"'{e.name}' is PROTECTED in {owner.name}",
                     f"only {owner.name} and the function blocks that extend it may use it")

    def _bit_access(self, e: A.BitAccess, ctx: Context, expected: Any) -> T.Type:
        base = self.expr(e.base, ctx)
        if base is T.ERROR:
            return T.ERROR
        b = T.strip(base)
        if not (isinstance(b, T.Elementary) and b.is_integral):
            self.err("E021", e.span, f"bit access needs an integer or bit string, not {base}")
            return T.ERROR
        if e.bit >= b.bits:
            self.err("E029", e.span, f"bit {e.bit} does not exist in {_a(base)} (bits 0..{b.bits - 1})")
            return T.ERROR
        return T.BOOL

    def _index(self, e: A.Index, ctx: Context, expected: Any) -> T.Type:
        base = self.expr(e.base, ctx)
        index_types = [self.expr(i, ctx) for i in e.indices]
        if base is T.ERROR:
            return T.ERROR
        b = _through_reference(T.strip(base))
        if isinstance(b, T.StringType):
            return self._string_index(e, b, index_types, ctx)
        if not isinstance(b, T.ArrayType):
            self.err("E029", e.span, f"'{_text(e.base)}' is {_a(base)}, not an array")
            return T.ERROR
        if len(e.indices) != len(b.dims):
            self.err("E029", e.span, f"'{_text(e.base)}' has {len(b.dims)} dimension(s), "
                     f"indexed with {len(e.indices)}")
            return T.ERROR
        for idx, t, (lo, hi) in zip(e.indices, index_types, b.dims):
            ts = T.strip(t)
            if t is not T.ERROR and not (isinstance(ts, T.IntLiteralType) or (
                    isinstance(ts, T.Elementary) and ts.is_integral) or isinstance(ts, T.EnumType)):
                self.err("E029", idx.span, f"an array index must be an integer, not {t}")
                continue
            value = const_int(idx, lambda x: self._enum_or_const(x, ctx))
            if value is not None and lo is not None and not lo <= value <= hi:
                self.err("E029", idx.span, f"index {value} is outside {lo}..{hi} of "
                         f"'{_text(e.base)}'")
        return b.element

    def _string_index(self, e: A.Index, s: T.StringType, index_types: list[T.Type],
                      ctx: Context) -> T.Type:
        """`text[i]`: the character code at position i (0-based) of a STRING, a BYTE (a
        WORD of a WSTRING), as CODESYS and TwinCAT read and write it; 0..length."""
        if len(e.indices) != 1:
            self.err("E029", e.span, f"'{_text(e.base)}' is a string: one index, not "
                     f"{len(e.indices)}")
            return T.ERROR
        (idx,), (t,) = e.indices, index_types
        ts = T.strip(t)
        if t is not T.ERROR and not (isinstance(ts, T.IntLiteralType) or (
                isinstance(ts, T.Elementary) and ts.is_integral)):
            self.err("E029", idx.span, f"a string index must be an integer, not {t}")
            return T.ERROR
        value = const_int(idx, lambda x: self._enum_or_const(x, ctx))
        if value is not None and not 0 <= value <= s.length:
            self.err("E029", idx.span, f"index {value} is outside 0..{s.length} of "
                     f"'{_text(e.base)}'")
        return T.ELEMENTARY["WORD" if s.wide else "BYTE"]

    def _deref(self, e: A.Deref, ctx: Context, expected: Any) -> T.Type:
        base = self.expr(e.base, ctx)
        if base is T.ERROR:
            return T.ERROR
        b = T.strip(base)
        if isinstance(b, T.PointerType) and b.kind in ("POINTER", "REF_TO"):
            return b.target
        if isinstance(b, T.PouInstanceType) and isinstance(e.base, (A.This, A.Super)):
            return b
        self.err("E021", e.span, f"^ dereferences a POINTER TO or REF_TO, not {_a(base)}")
        return T.ERROR

    def _call_expr(self, e: A.Call, ctx: Context, expected: Any) -> T.Type:
        t = self.call(e, ctx, statement=False)
        if t is T.VOID:
            self.err("E015", e.span, f"'{_text(e.callee)}(...)' returns no value")
            return T.ERROR
        return t

    def _unary(self, e: A.Unary, ctx: Context, expected: Any) -> T.Type:
        t = self.expr(e.operand, ctx, expected)
        if t is T.ERROR:
            return t
        s = T.strip(t)
        if isinstance(s, T.EnumType) and not s.strict:
            if not (e.op == "NOT" and s.flags):
                self._warn_enum_as_integer(e, s, f"the enumeration {s.name} used as an "
                                           f"integer in {e.op}")
            s = s.base
        if e.op == "NOT":
            if s is T.BOOL or isinstance(s, T.Elementary) and s.is_integral:
                return s
            if isinstance(s, T.IntLiteralType):
                return T.concrete(s)
            self.err("E021", e.span, f"NOT needs a BOOL, integer or bit string, not {t}")
            return T.ERROR
        if isinstance(s, T.IntLiteralType):
            return T.IntLiteralType(-s.value if e.op == "-" and s.value is not None else s.value)
        if isinstance(s, T.RealLiteralType) or isinstance(s, T.Elementary) and (
                s.is_numeric or s.category == "time" or s.is_bits and e.op == "+"):
            return s
        self.err("E021", e.span, f"unary {e.op} needs a number or TIME, not {t}")
        return T.ERROR

    def _binary(self, e: A.Binary, ctx: Context, expected: Any) -> T.Type:
        lt = self.expr(e.left, ctx, expected)
        rt = self.expr(e.right, ctx, lt if isinstance(T.strip(lt), T.EnumType) else expected)
        if lt is T.ERROR or rt is T.ERROR:
            return T.ERROR if e.op not in _CMP_OPS else T.BOOL
        op = e.op
        result = _binary_type(op, T.strip(lt), T.strip(rt))
        if result is None and op in _CMP_OPS:
            result = self._enum_integer_comparison(e, T.strip(lt), T.strip(rt))
        elif result is None:
            result = self._enum_arithmetic(e, T.strip(lt), T.strip(rt))
        if result is None:
            self.err("E021", e.span, f"operator {op} cannot combine {lt} and {rt}",
                     *_binary_hint(op, T.strip(lt), T.strip(rt)))
            return T.ERROR if op not in _CMP_OPS else T.BOOL
        if isinstance(result, T.IntLiteralType) and isinstance(T.strip(lt), T.IntLiteralType) \
                and isinstance(T.strip(rt), T.IntLiteralType):
            value = const_int(e, lambda x: None)
            return T.IntLiteralType(value)
        operands = T.common_type(lt, rt)
        if isinstance(operands, T.Elementary) and operands.category == "real":
            # A literal operand of a REAL operation is a REAL constant (single precision).
            for side in (e.left, e.right):
                self._type_literal(side, operands)
        return result

    def _enum_integer_comparison(self, e: A.Binary, a: T.Type, b: T.Type) -> Optional[T.Type]:
        """BOOL (with W003) for an enumeration compared with an integer, which CODESYS
        and TwinCAT allow unless the type has {attribute 'strict'}; else None."""
        enum, other = (a, b) if isinstance(a, T.EnumType) else (b, a)
        if not isinstance(enum, T.EnumType) or enum.strict or isinstance(other, T.EnumType) \
                or not (isinstance(other, T.IntLiteralType) or _integral(other)):
            return None
        self.diags.append(warning("W003", e.span, f"the enumeration {enum.name} compared "
                                  "with an integer", "CODESYS and TwinCAT accept it unless the "
                                  "type has {attribute 'strict'}; IEC 61131-3 needs TO_"
                                  f"{enum.base.name}"))
        return T.BOOL

    def _enum_arithmetic(self, e: A.Binary, a: T.Type, b: T.Type) -> Optional[T.Type]:
        """The type of arithmetic or a bit operation on enumeration values, computed on
        the base type as CODESYS and TwinCAT do unless the type has {attribute 'strict'}
        (W003, without it for AND, OR and XOR of {attribute 'flags'} enumerations); else
        None."""
        enums = [t for t in (a, b) if isinstance(t, T.EnumType)]
        if not enums or any(t.strict for t in enums):
            return None
        result = _binary_type(e.op, *(t.base if isinstance(t, T.EnumType) else t
                                      for t in (a, b)))
        if result is not None and not (e.op in _LOGIC_OPS and all(t.flags for t in enums)):
            self._warn_enum_as_integer(e, enums[0], f"the enumeration {enums[0].name} used "
                                       f"as an integer in {e.op}")
        return result

    def _warn_enum_as_integer(self, e: A.Expr, enum: T.EnumType, message: str) -> None:
        self.diags.append(warning("W003", e.span, message, "CODESYS and TwinCAT compute it "
                                  f"on the base type {enum.base.name} unless the type has "
                                  "{attribute 'strict'}; IEC 61131-3 needs TO_"
                                  f"{enum.base.name}"))

    def _type_literal(self, e: A.Expr, t: T.Type) -> None:
        """Give an untyped literal (possibly negated) the type its context decided."""
        while isinstance(e, A.Unary) and isinstance(self.types.get(id(e)),
                                                     (T.IntLiteralType, T.RealLiteralType)):
            self.types[id(e)] = t
            e = e.operand
        if isinstance(self.types.get(id(e)), (T.IntLiteralType, T.RealLiteralType)):
            self.types[id(e)] = t

    # ---------------------------------------------------------------- calls

    def call(self, c: A.Call, ctx: Context, statement: bool) -> T.Type:
        """Check a call; its result type (VOID for FB, program and action calls)."""
        callee = c.callee
        if type(callee) is A.Name:       # (`GVL.fb(...)` is an instance's call, below)
            key = callee.name.upper()
            var = self._lookup_var(key, ctx)
            if var is None and key in ctx.pou.actions:
                self.symbols[id(callee)] = ActionRef(ctx.pou, ctx.pou.actions[key])
                return self._action_args(ctx.pou, c, ctx)
            if var is None:
                pou = self.scope.pous.get(key)
                if pou is not None and pou.kind == "FUNCTION":
                    self.symbols[id(callee)] = pou
                    self._check_args(pou, c.args, c.span, ctx, is_function=True)
                    return pou.return_type
                if pou is not None and pou.kind == "PROGRAM":
                    self.symbols[id(callee)] = pou
                    self._check_args(pou, c.args, c.span, ctx, is_function=False)
                    return T.VOID
                std = stdlib.STANDARD_FUNCTIONS.get(key)
                if std is not None:
                    self.symbols[id(callee)] = std
                    if key == "SIZEOF" and self._sizeof_of_type(c, ctx):
                        return T.UDINT
                    return self._check_std_call(std, c, ctx)
                conv = stdlib.conversion(key)
                if conv is not None:
                    self.symbols[id(callee)] = Conversion(key, *conv)
                    return self._check_conversion(callee.name, conv, c, ctx)
                if pou is not None:
                    self.err("E015", callee.span, f"{_describe_symbol(pou)} is not callable; "
                             "call an instance of it")
                    self._type_args(c, ctx)
                    return T.ERROR
                method = ctx.fb.method(key) if ctx.fb is not None else None
                if method is not None:   # a method of the same FB, called without THIS^.
                    self.symbols[id(callee)] = method
                    self._check_args(method, c.args, c.span, ctx, is_function=True)
                    return method.return_type
                self.err("E012", callee.span, f"unknown function or function block '{callee.name}'",
                         *did_you_mean(callee.name, [p.name for p in self.scope.pous.values()
                                                     if p.kind == "FUNCTION"] +
                                       list(stdlib.STANDARD_FUNCTIONS) + self._visible_names(ctx)))
                self._type_args(c, ctx)
                return T.ERROR
        callee_type = self.expr(callee, ctx)
        if callee_type is T.ERROR:
            self._type_args(c, ctx)
            return T.ERROR
        sym = self.symbols.get(id(callee))
        if isinstance(sym, PouSymbol) and sym.kind == "METHOD":
            self._check_args(sym, c.args, c.span, ctx, is_function=True)
            return sym.return_type
        if isinstance(sym, ActionRef):
            return self._action_args(sym.pou, c, ctx)
        ct = _through_reference(T.strip(callee_type))
        if isinstance(ct, T.PouInstanceType) and ct.pou.kind in ("FUNCTION_BLOCK", "PROGRAM"):
            self._check_args(ct.pou, c.args, c.span, ctx, is_function=False)
            return T.VOID
        self.err("E015", callee.span, f"'{_text(callee)}' is {_a(callee_type)}, which cannot be called")
        self._type_args(c, ctx)
        return T.ERROR

    def _sizeof_of_type(self, c: A.Call, ctx: Context) -> bool:
        """`SIZEOF(ST_Event)`, `SIZEOF(LREAL)`: SIZEOF of a type, as CODESYS and TwinCAT
        allow; the argument is typed as that type. False when the argument is no type
        name (a variable, or anything else: the usual check follows)."""
        if len(c.args) != 1 or c.args[0].name is not None:
            return False
        arg = c.args[0].value
        if type(arg) is not A.Name or self._lookup_var(arg.name, ctx) is not None:
            return False
        key = arg.name.upper()
        named = self.scope.types.get(key) or T.ELEMENTARY.get(key)
        if named is None:
            pou = self.scope.pous.get(key)
            named = T.PouInstanceType(pou) if pou is not None and \
                pou.kind == "FUNCTION_BLOCK" else None
        if named is None:
            return False
        self.types[id(arg)] = named
        self.types[id(c.args[0])] = named
        return True

    def _action_args(self, pou: PouSymbol, c: A.Call, ctx: Context) -> T.Type:
        """An action called with arguments: as TwinCAT has it, the inputs and outputs of
        the block it belongs to, set before and read after the action (E030 for a
        FUNCTION's action, whose inputs exist only while the function runs)."""
        if not c.args:
            return T.VOID
        if pou.kind == "FUNCTION":
            return self._no_args(c, f"an action of function {pou.name}")
        self._check_args(pou, c.args, c.span, ctx, is_function=False)
        return T.VOID

    def _no_args(self, c: A.Call, what: str) -> T.Type:
        if c.args:
            self.err("E030", c.args[0].span, f"{what} takes no arguments")
        return T.VOID

    def _type_args(self, c: A.Call, ctx: Context) -> None:
        for a in c.args:
            if a.value is not None:
                self.expr(a.value, ctx)

    def _check_args(self, pou: PouSymbol, args: tuple[A.Argument, ...], span: Span,
                    ctx: Context, is_function: bool) -> None:
        params = pou.params
        by_name = {p.name.upper(): p for p in params}
        positional = [p for p in params if p.section in ("VAR_INPUT", "VAR_IN_OUT")]
        given: dict[str, A.Argument] = {}
        seen_formal = False
        for i, a in enumerate(args):
            if a.name is None:
                if seen_formal:
                    self.err("E033", a.span, "a positional argument cannot follow formal ones")
                    self.expr(a.value, ctx)
                    continue
                if i >= len(positional):
                    self.err("E030", a.span, f"{pou.name} takes {len(positional)} positional "
                             f"argument(s), this is argument {i + 1}")
                    self.expr(a.value, ctx)
                    continue
                param = positional[i]
            else:
                seen_formal = True
                key = a.name.upper()
                param = by_name.get(key) or _EXECUTION_CONTROL.get(key)
                if param is None:
                    self.err("E031", a.span, f"{pou.name} has no parameter '{a.name}'",
                             *did_you_mean(a.name, [p.name for p in params]))
                    if a.value is not None:
                        self.expr(a.value, ctx)
                    continue
            pkey = param.name.upper()
            if pkey in given:
                self.err("E033", a.span, f"parameter '{param.name}' is given twice")
            given[pkey] = a
            self._check_arg(pou, param, a, ctx)
        if is_function and args and all(a.name is None for a in args) and len(args) < len(positional):
            self.err("E030", span, f"{pou.name} takes {len(positional)} argument(s), "
                     f"{len(args)} given")
        for p in params:
            if p.section == "VAR_IN_OUT" and p.name.upper() not in given:
                self.err("E033", span, f"the VAR_IN_OUT '{p.name}' of {pou.name} must be given")

    def _check_arg(self, pou: PouSymbol, param: VarSymbol, a: A.Argument, ctx: Context) -> None:
        if a.output:
            if param.section != "VAR_OUTPUT":
                self.err("E033", a.span, f"'{param.name}' is an input of {pou.name}; "
                         "pass it with :=, not =>")
                if a.value is not None:
                    self.expr(a.value, ctx)
                return
            if a.value is None:
                return
            target = self.target(a.value, ctx)
            source = T.BOOL if a.negated else param.type
            if a.negated and T.strip(param.type) is not T.BOOL:
                self.err("E032", a.span, f"NOT applies to BOOL outputs; '{param.name}' is {param.type}")
            elif target is not T.ERROR and not T.widens(source, _through_reference(target)) \
                    and not _same_type(source, target):
                self.err("E032", a.value.span, f"output '{param.name}' is {param.type}, it "
                         f"cannot be stored in {_a(target)}")
            return
        if param.section == "VAR_OUTPUT" and a.name is not None:
            self.err("E033", a.span, f"'{param.name}' is an output of {pou.name}; read it "
                     "with =>, not :=")
            if a.value is not None:
                self.expr(a.value, ctx)
            return
        if a.value is None:
            return
        t = self.expr(a.value, ctx, param.type)
        if param.section == "VAR_IN_OUT":
            if not isinstance(a.value, (A.Name, A.Member, A.Index, A.Deref)):
                if param.constant:   # read only: a literal or an expression will do
                    self._arg_assignable(param.type, t, a.value, f"'{param.name}' of {pou.name}")
                else:
                    self.err("E033", a.value.span,
                             f"the VAR_IN_OUT '{param.name}' needs a variable")
                return
            if t is not T.ERROR and not _refers_as(t, param.type) and not (
                    _variable_length(T.strip(param.type))
                    and _fits_variable_length(param.type, t)):
                self.err("E032", a.value.span, f"the VAR_IN_OUT '{param.name}' is "
                         f"{param.type}, {_a(t)} cannot be passed")
            elif t is not T.ERROR and not param.constant:
                # The callee may write it: what could not be assigned cannot be passed
                # (a VAR_IN_OUT CONSTANT only reads it).
                self._check_writable(a.value, ctx)
            return
        self._arg_assignable(param.type, t, a.value, f"'{param.name}' of {pou.name}")

    def _arg_assignable(self, target: T.Type, source: T.Type, expr: A.Expr, what: str) -> None:
        before = len(self.diags)
        if self.assignable(_through_reference(target), source, expr):
            return
        # Re-label the assignment diagnostic as an argument mismatch.
        d = self.diags[before]
        if d.code == "E020":
            self.diags[before] = error("E032", d.span, f"argument {what} is {target}; "
                                       f"{_a(source)} cannot be passed", *d.notes)

    def _check_std_call(self, f: stdlib.StdFunction, c: A.Call, ctx: Context) -> T.Type:
        args = list(c.args)
        if any(a.output for a in args):
            self.err("E033", c.span, f"{f.name} has no outputs")
        named = [a for a in args if a.name is not None]
        if named and len(named) != len(args):
            self.err("E033", c.span, f"{f.name}: use either all positional or all formal arguments")
            self._type_args(c, ctx)
            return T.ERROR
        params = list(f.params)
        if f.extensible and len(args) > len(params):
            last = params[-1]
            base = last.name.rstrip("0123456789")
            first_n = int(last.name[len(base):]) if last.name[len(base):] else len(params) - 1
            for k in range(len(args) - len(params)):
                params.append(stdlib.Param(f"{base}{first_n + 1 + k}", last.constraint, last.shared))
        bound: list[tuple[stdlib.Param, A.Argument]] = []
        if named:
            for a in args:
                p = stdlib.parameter_named(params, a.name)
                if p is None:
                    self.err("E031", a.span, f"{f.name} has no parameter '{a.name}'",
                             *did_you_mean(a.name, [p.name for p in params]))
                    self.expr(a.value, ctx) if a.value is not None else None
                    continue
                bound.append((p, a))
            given = {p.name for p, _ in bound}
            missing = [p.name for p in params if p.name not in given]
            if missing:
                self.err("E030", c.span, f"{f.name} needs {', '.join(missing)}")
        else:
            if len(args) != len(params):
                need = f"at least {len(f.params)}" if f.extensible else str(len(params))
                self.err("E030", c.span, f"{f.name} takes {need} argument(s), {len(args)} given")
                if len(args) > len(params):
                    for a in args[len(params):]:
                        self.expr(a.value, ctx)
            bound = list(zip(params, args))
        shared: list[tuple[T.Type, A.Argument]] = []
        result_arg: Optional[T.Type] = None
        failed = False
        for p, a in bound:
            if a.value is None:
                continue
            t = self.expr(a.value, ctx)
            if result_arg is None:
                result_arg = t
            if t is T.ERROR:
                failed = True
                continue
            if not stdlib.satisfies(t, p.constraint):
                self.err("E032", a.value.span, f"{f.name}: argument {p.name} must be "
                         f"{p.constraint}, not {t}")
                failed = True
                continue
            if p.shared:
                shared.append((t, a))
        if failed:
            return T.ERROR if f.result in ("T", "POINTER", "REF_TO") else _named_type(f.result)
        if f.name in ("LOWER_BOUND", "UPPER_BOUND"):
            self._check_bound_dimension(f, bound, ctx)
        common: Optional[T.Type] = None
        for t, a in shared:
            common = t if common is None else T.common_type(common, t)
            if common is None:
                self.err("E032", a.value.span, f"{f.name}: the arguments have no common type "
                         f"(here {t})", "convert them to one type first")
                return T.ERROR
        if common is not None and any(p.constraint == "ANY_REAL" and p.shared for p in f.params):
            common = stdlib.real_for(common)
        if f.result == "T":
            if isinstance(common, T.IntLiteralType):
                return T.IntLiteralType(None)   # still adapts to its context, like a literal
            return common if common is not None else T.ERROR
        if f.result in ("POINTER", "REF_TO"):
            return T.PointerType(f.result, result_arg if result_arg is not None else T.ERROR)
        if f.name == "__ISVALIDREF":
            self._check_reference_argument(f, args)
        return _named_type(f.result)

    def _check_reference_argument(self, f: stdlib.StdFunction, args: list[A.Argument]) -> None:
        """The argument of __ISVALIDREF is a REFERENCE TO variable (its binding, not the
        value it refers to, is what the function looks at)."""
        value = args[0].value if args else None
        sym = self.symbols.get(id(value)) if value is not None else None
        if value is not None and not (isinstance(value, (A.Name, A.Member)) and
                                      isinstance(sym, VarSymbol) and
                                      isinstance(sym.type, T.PointerType) and
                                      sym.type.kind == "REFERENCE"):
            self.err("E032", value.span, f"{f.name} takes a REFERENCE TO variable")

    def _check_bound_dimension(self, f: stdlib.StdFunction,
                               bound: list[tuple[stdlib.Param, A.Argument]], ctx: Context) -> None:
        """DIM of LOWER_BOUND/UPPER_BOUND: a constant naming a dimension of the array."""
        given = {p.name: a.value for p, a in bound if a.value is not None}
        array, dim = given.get("ARR"), given.get("DIM")
        if array is None or dim is None:
            return
        value = const_int(dim, lambda x: self._enum_or_const(x, ctx))
        if value is None:
            self.err("E032", dim.span, f"{f.name}: the dimension DIM must be a constant "
                     "(1 for the first)")
            return
        count = len(T.strip(self.types[id(array)]).dims)
        if not 1 <= value <= count:
            self.err("E029", dim.span, f"'{_text(array)}' has {count} dimension(s); "
                     f"{f.name} cannot ask for dimension {value}")

    def _check_conversion(self, name: str, conv: tuple, c: A.Call, ctx: Context) -> T.Type:
        source, target, kind = conv
        if len(c.args) != 1 or c.args[0].output or c.args[0].value is None:
            self.err("E030", c.span, f"{name} takes one input")
            self._type_args(c, ctx)
            return target
        arg = c.args[0]
        if arg.name is not None and arg.name.upper() != "IN":
            self.err("E031", arg.span, f"{name} has no parameter '{arg.name}' (it is IN)")
        t = self.expr(arg.value, ctx, source)
        s = T.strip(t)
        if t is T.ERROR:
            return target
        if source is None:
            integral = isinstance(s, T.IntLiteralType) or isinstance(s, T.Elementary) and \
                s.is_integral
            if kind in ("from_bcd", "to_bcd") and not integral:
                self.err("E032", arg.value.span, f"{name} converts an integer or bit string, "
                         f"not {_a(t)}")
            return target
        ok = T.widens(t, source) or _same_type(t, source) or (
            isinstance(s, T.IntLiteralType) and isinstance(source, T.Elementary)
            and (source.is_integral or source.category == "real")
            and (s.value is None or source.category == "real" or T.fits(s.value, source))) or (
            isinstance(s, T.RealLiteralType) and isinstance(source, T.Elementary)
            and source.category == "real") or (
            isinstance(s, T.EnumType) and isinstance(source, T.Elementary) and source.is_integer)
        if not ok:
            self.err("E032", arg.value.span, f"{name} converts {_a(source)}, not {_a(t)}")
        elif isinstance(s, T.RealLiteralType) or isinstance(s, T.IntLiteralType) and \
                _is_literal(arg.value):
            # A constant argument is a value of the input type: LREAL_TO_STRING(1.0 / 3.0)
            # converts the LREAL 0.333..., not a REAL. Integer constant arithmetic stays
            # integer (REAL_TO_INT(7 / 2) converts 3).
            self._type_literal(arg.value, source)
        return target


_GLOBAL_POU = PouSymbol("GLOBAL", "<globals>", Span("<globals>", 0, 0, 0, 0))

# EN and ENO, which every call of a FUNCTION, METHOD, FB or PROGRAM may give (IEC
# 61131-3 execution control) unless the POU declares variables of these names.
_EXECUTION_CONTROL = {name: VarSymbol(name, T.BOOL, section, _GLOBAL_POU.span)
                      for name, section in (("EN", "VAR_INPUT"), ("ENO", "VAR_OUTPUT"))}


def _is_reference_variable(sym: Any) -> bool:
    """Whether `sym` is a variable declared REFERENCE TO something."""
    return isinstance(sym, VarSymbol) and isinstance(sym.type, T.PointerType) and \
        sym.type.kind == "REFERENCE"


def _modifiers(decl: Any) -> set[str]:
    """The modifiers (ABSTRACT, FINAL, PRIVATE, ...) of a POU, method or property
    declaration, upper-case."""
    return {m.upper() for m in getattr(decl, "modifiers", ())}


def _a(t: T.Type, capital: bool = False) -> str:
    """`t` with an indefinite article, for messages ('an INT', 'a REAL', 'the integer 5')."""
    if isinstance(t, T.IntLiteralType):
        text = f"the integer {t.value}" if t.value is not None else "an integer constant"
    elif isinstance(t, T.RealLiteralType):
        text = "a real constant"
    else:
        name = str(t)
        text = f"{'an' if name[:1] in 'AEIO' else 'a'} {name}"
    return text[0].upper() + text[1:] if capital else text


def _named_type(name: str) -> T.Type:
    if name == "VOID":
        return T.VOID
    if name in T.ELEMENTARY:
        return T.ELEMENTARY[name]
    return {"STRING": T.STRING, "WSTRING": T.WSTRING}[name]


def _through_reference(t: T.Type) -> T.Type:
    """A REFERENCE TO T is used as the T it refers to."""
    if isinstance(t, T.PointerType) and t.kind == "REFERENCE":
        return t.target
    return t


def _is_literal(e: A.Expr) -> bool:
    """Whether `e` is a number literal, possibly negated."""
    while isinstance(e, A.Unary) and e.op in ("-", "+"):
        e = e.operand
    return isinstance(e, (A.IntegerLiteral, A.RealLiteral))


def _variable_length(t: T.Type) -> bool:
    """Whether `t` is an array with a `*` dimension (its bounds are the caller's)."""
    return isinstance(t, T.ArrayType) and any(lo is None for lo, _ in t.dims)


def _fits_variable_length(param: T.Type, arg: T.Type) -> bool:
    """Whether an array `arg` may be passed to the ARRAY[*] VAR_IN_OUT type `param`: as
    many dimensions, the fixed ones alike, and the same element type."""
    p, a = T.strip(param), T.strip(arg)
    return isinstance(a, T.ArrayType) and len(a.dims) == len(p.dims) and \
        all(lo is None or (lo, hi) == d for (lo, hi), d in zip(p.dims, a.dims)) and \
        _same_type(p.element, a.element)


def _same_type(a: T.Type, b: T.Type) -> bool:
    a, b = T.strip(a), T.strip(b)
    if a is b or a == b:
        return True
    return isinstance(a, T.StringType) and isinstance(b, T.StringType) and a.wide == b.wide


def _refers_as(source: T.Type, target: T.Type) -> bool:
    """Whether a reference to a `source` (a VAR_IN_OUT, REFERENCE TO or POINTER TO) may
    stand for one to a `target`: the same type, or an instance of an FB derived from the
    FB `target` (polymorphism, as CODESYS allows; calls dispatch to the derived methods)."""
    if _same_type(source, target):
        return True
    s, t = T.strip(source), T.strip(target)
    return isinstance(s, T.PouInstanceType) and isinstance(t, T.PouInstanceType) and \
        t.pou.kind == "FUNCTION_BLOCK" and s.pou.derives_from(t.pou)


def _range_text(t: T.Type) -> str:
    if isinstance(t, T.SubrangeType):
        return f"{t.low}..{t.high}"
    s = T.strip(t)
    if isinstance(s, T.Elementary):
        lo, hi = s.range
        return f"{lo}..{hi}"
    return str(t)


def _conversion_name(source: T.Type, target: T.Type) -> str:
    return f"{T.strip(source)}_TO_{T.strip(target)}"


def _describe_symbol(sym: Any) -> str:
    if isinstance(sym, PouSymbol):
        kinds = {"FUNCTION": "function", "FUNCTION_BLOCK": "function block type",
                 "PROGRAM": "program", "INTERFACE": "interface", "METHOD": "method"}
        return f"the {kinds.get(sym.kind, sym.kind.lower())} '{sym.name}'"
    if isinstance(sym, tuple) and isinstance(sym[0], T.EnumType):
        return f"a value of the enumeration {sym[0].name}"
    return "not a variable"


def _text(e: A.Expr) -> str:
    """Short source-like text of an expression, for messages."""
    from ..frontend.printer import format_expr

    text = format_expr(e)
    return text if len(text) <= 40 else text[:37] + "..."


def _null_literal(t: T.Type) -> bool:
    return isinstance(t, T.IntLiteralType) and t.value == 0


def _binary_type(op: str, a: T.Type, b: T.Type) -> Optional[T.Type]:
    """The result type of `a op b`, or None when the operator does not apply."""
    if op in _LOGIC_OPS:
        if a is T.BOOL and b is T.BOOL:
            return T.BOOL
        if _integral(a) and _integral(b):
            return T.common_type(a, b)
        return None
    if op in _CMP_OPS:
        if isinstance(a, T.EnumType) or isinstance(b, T.EnumType):
            return T.BOOL if a is b else None
        if isinstance(a, T.StringType) and isinstance(b, T.StringType):
            return T.BOOL if a.wide == b.wide else None
        if _numeric(a) and _numeric(b):
            return T.BOOL
        if a is T.BOOL and b is T.BOOL:
            return T.BOOL
        if isinstance(a, T.Elementary) and isinstance(b, T.Elementary) and a.category == b.category:
            return T.BOOL
        if isinstance(a, T.PointerType) and isinstance(b, T.PointerType):
            return T.BOOL
        if op in ("=", "<>") and (T.is_nullable(a) and _null_literal(b) or
                                  _null_literal(a) and T.is_nullable(b)):
            return T.BOOL           # p <> 0, ia = 0: tests for the null reference
        if op in ("=", "<>") and T.is_interface(a) and T.is_interface(b):
            return T.BOOL           # the same instance
        return None
    if op in ("+", "-"):
        if _numeric(a) and _numeric(b):
            return _arith(a, b)
        ta, tb = _category(a), _category(b)
        if ta == "time" and tb == "time":
            return T.common_type(a, b)
        if ta in ("tod", "dt") and tb == "time":
            return a
        if op == "-" and ta in ("date", "tod", "dt") and ta == tb:
            return T.ELEMENTARY["LTIME" if a.long or b.long else "TIME"]
        return None
    if op in ("*", "/"):
        if _numeric(a) and _numeric(b):
            return _arith(a, b)
        if _category(a) == "time" and _numeric(b):
            return a
        if op == "*" and _numeric(a) and _category(b) == "time":
            return b
        return None
    if op == "MOD":
        if _integral(a) and _integral(b):
            return T.common_type(a, b)
        return None
    if op == "**":
        if _numeric(a) and _numeric(b):
            if isinstance(a, (T.IntLiteralType, T.RealLiteralType)):
                return T.LREAL if isinstance(b, T.Elementary) and b.bits == 64 else T.REAL
            return stdlib.real_for(a)
        return None
    raise AssertionError(op)


def _arith(a: T.Type, b: T.Type) -> Optional[T.Type]:
    common = T.common_type(a, b)
    if common is not None:
        return common
    # CODESYS mixes integers and reals freely; the real operand's type wins.
    for x, y in ((a, b), (b, a)):
        if isinstance(x, T.Elementary) and x.category == "real" and isinstance(y, T.Elementary):
            return x
    return None


def _numeric(t: T.Type) -> bool:
    return isinstance(t, (T.IntLiteralType, T.RealLiteralType)) or (
        isinstance(t, T.Elementary) and (t.is_numeric or t.is_bits))


def _integral(t: T.Type) -> bool:
    return isinstance(t, T.IntLiteralType) or (isinstance(t, T.Elementary) and t.is_integral)


def _category(t: T.Type) -> Optional[str]:
    return t.category if isinstance(t, T.Elementary) else None


def _binary_hint(op: str, a: T.Type, b: T.Type) -> tuple[str, ...]:
    strict = next((t for t in (a, b) if isinstance(t, T.EnumType) and t.strict), None)
    if strict is not None:
        return (f"{strict.name} has {{attribute 'strict'}}: convert it explicitly, e.g. "
                f"TO_{strict.base.name}",)
    if op in _LOGIC_OPS and (a is T.BOOL) != (b is T.BOOL):
        return ("both operands must be BOOL, or both integers/bit strings",)
    if _numeric(a) and _numeric(b):
        return (f"convert one side explicitly, e.g. {T.concrete(a)}_TO_{T.concrete(b)}",)
    return ()
