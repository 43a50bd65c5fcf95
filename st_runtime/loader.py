"""From paths on disk to a checked program: the front half of the pipeline, in one call.

Also what a directory given as a target stands for (`source_files`): every ST text file
(`.st`, `.EXP`), TwinCAT object and task file, PLCopen XML project (an `.xml` file whose
root is a PLCopen `<project>`; other XML is not a source) and CODESYS per-object file
(`.gvl`, `.struct`, `.itf`, `.meth`...) under it, except what a tool generated or keeps
for itself: hidden folders (`.git`, `.vs`...), and in a Beremiz or OpenPLC project (a
folder holding `beremiz.xml` or `plc.xml`, and the folders under it) everything but its
PLCopen XML: the editor keeps the program in `plc.xml` and writes the ST it compiles
(`build/plc.st`, `build/generated_plc.st`, an exported `generated_st_code.st`) as a copy
of what `plc.xml` declares, so `build/` is not entered and the ST files are not taken.
A file named on the command line is always read; one that holds no ST (a TwinCAT text
list or visualisation, a CODESYS native XML export of an LD or CFC POU) is an E009
naming what it is. CODESYS native exports of POUs (`*_xml.xml` whose root is
`<ExportFile>`) are sources of a directory too, so that a folder of LD/CFC objects says
why nothing in it runs.

A TwinCAT PLC project folder (one holding a `.plcproj`) stands for exactly the files
its project file compiles (`<Compile Include="POUs\\MAIN.TcPOU">`, tasks included), as
TwinCAT builds it: files the project does not list (stale copies, backups) are left
out, and a listed file that does not exist is an E004 at its Include in the project
file. A `.plcproj` named on the command line stands for its folder the same way.

The files of a CODESYS project kept one object to a file are assembled here: the
member files (`FB_X.Start.st`, `FB_X.fb.st^/Start.meth.st`) are parsed as members and
attached to their POU wherever it is declared (see `frontend.object_files`).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Iterable, Optional

from .diagnostics import Diagnostic, error
from .frontend.ast import CompilationUnit, ConfigDecl, GlobalVarDecl, InterfaceDecl, PouDecl
from .frontend.conditional import Defines
from .frontend import object_files, plcopen, twincat
from .frontend.parser import parse_file, parse_source
from .frontend.xml_layout import XmlError
from .libraries import library_units, select as select_libraries, sources as library_sources
from .libraries import namespaces as library_namespaces, service_stubs as library_service_stubs
from .libraries.tcunit_source import without_tcunit_source
from .nesting import deep_recursion, deepest, too_deep_message
from .semantics.checker import CheckedProgram, check
from .semantics.types import find_target, target_scope
from .source import SourceError, SourceFile, Span, read_source
from .stubs import keep_diagnostic

# What a directory's ST sources are: ST text, CODESYS 2.3 exports, TwinCAT 3 objects
# and task objects, CODESYS per-object files (PLCopen XML files are told by content).
ST_SUFFIXES = (".st", ".exp", *twincat.SUFFIXES, twincat.TASK_SUFFIX, *object_files.SUFFIXES)
# What marks a Beremiz / OpenPLC project folder, whose build/ folder is generated output.
_BEREMIZ_MARKS = ("beremiz.xml", "plc.xml")
_KINDS = ("ST files (.st, .EXP), TwinCAT objects (.TcPOU, .TcDUT, .TcGVL, .TcIO, .TcTLEO, "
          ".TcTTO), PLCopen XML (plc.xml) or CODESYS object files (.gvl, .struct, .itf, ...)")
# CODESYS native XML exports of one object, as sync add-ons name them (`X.pou_xml.xml`).
_NATIVE_SUFFIX = "_xml.xml"


@dataclass
class LoadResult:
    """Sources read, the checked program (None when there are errors), and diagnostics."""

    sources: dict[str, SourceFile] = field(default_factory=dict)
    program: Optional[CheckedProgram] = None
    diagnostics: list[Diagnostic] = field(default_factory=list)

    @property
    def errors(self) -> list[Diagnostic]:
        """The diagnostics that are errors."""
        return [d for d in self.diagnostics if d.is_error]


def source_files(directory: Path) -> list[str]:
    """The sources under `directory` (see the module docstring), sorted."""
    return _sources_under(directory)[0]


def _sources_under(directory: Path, references: Optional[list[tuple[str, Span]]] = None,
                   library_files: Optional[dict[str, str]] = None
                   ) -> tuple[list[str], list[Diagnostic]]:
    """The sources under `directory`, sorted, and the diagnostics of the TwinCAT project
    files found on the way (a listed file that does not exist); the libraries those
    project files reference are added to `references`, the files of library projects to
    `library_files` (see `_project_listing`)."""
    found: list[str] = []
    diags: list[Diagnostic] = []

    def walk(folder: Path, in_project: bool) -> None:
        entries = sorted(folder.iterdir())
        projects = [e for e in entries if e.is_file() and
                    e.suffix.lower() == twincat.PROJECT_SUFFIX]
        if projects:
            listed = [_project_listing(p, references, library_files) for p in projects]
            for _, project_diags in listed:
                diags.extend(project_diags)
            if any(files is not None for files, _ in listed):
                found.extend(f for files, _ in listed for f in files or ())
                return
        in_project = in_project or any(e.name.lower() in _BEREMIZ_MARKS and e.is_file()
                                       for e in entries)
        for entry in entries:
            if entry.name.startswith("."):
                continue
            if entry.is_dir():
                if not (in_project and entry.name.lower() == "build"):
                    walk(entry, in_project)
            elif entry.is_file() and is_source(entry) and \
                    not (in_project and entry.suffix.lower() != plcopen.SUFFIX):
                found.append(str(entry))

    walk(directory, False)
    return sorted(set(found)), diags


def _project_listing(project: Path, references: Optional[list[tuple[str, Span]]] = None,
                     library_files: Optional[dict[str, str]] = None
                     ) -> tuple[Optional[list[str]], list[Diagnostic]]:
    """The sources TwinCAT project file `project` compiles (None when it cannot be read:
    the folder is then taken as any other), and an E004 for each listed file that does
    not exist. Listed files that hold no ST (visualisations, text lists) are left out.
    The libraries it references are added to `references` (name, where, the namespace
    the project gives it or None); when it is a library project (`twincat.
    library_identity`), its files go to `library_files` (file -> the library's name)."""
    try:
        source = read_source(str(project))
    except SourceError as exc:
        return None, [error(exc.code, exc.span, exc.message)]
    try:
        items = twincat.project_items(source.text)
        if references is not None:
            spaces = twincat.reference_namespaces(source.text)
            references.extend((name, _span_at(source, offset, len(name)),
                               spaces.get(name.upper()))
                              for name, offset in twincat.project_references(source.text))
        identity = twincat.library_identity(source.text) if library_files is not None else None
    except XmlError as exc:
        return None, [error("E009", _span_at(source, exc.offset), exc.message)]
    files: list[str] = []
    diags: list[Diagnostic] = []
    missing: dict[str, list[tuple[str, int]]] = {}     # a missing folder: its files
    for include, relative, offset in items:
        path, folder = _on_disk(project.parent, relative)
        if path is None and not folder:
            diags.append(error("E004", _span_at(source, offset, len(include)),
                               f"the project lists '{include}', and there is no such file"))
        elif path is None:
            missing.setdefault(folder, []).append((include, offset))
        elif is_source(path):
            files.append(str(path))
    if identity is not None:
        library_files.update((file, identity[0]) for file in files)
    for folder, listed in missing.items():       # one diagnostic for a missing folder
        include, offset = listed[0]
        folder = folder.replace("/", "\\") if "\\" in include else folder
        more = (f"the project lists {len(listed) - 1} more file(s) in that folder",) \
            if len(listed) > 1 else ()
        diags.append(error("E004", _span_at(source, offset, len(include)),
                           f"the project lists '{include}', and there is no folder "
                           f"'{folder}'", *more))
    return files, diags


def _on_disk(base: Path, relative: str) -> tuple[Optional[Path], str]:
    """The file `relative` (with `/`) names under `base`, its names matched without
    regard to case where the exact name is not there (TwinCAT projects come from
    Windows, whose file names ignore case); when there is none, the first folder of
    `relative` that does not exist ('' when only the file is missing)."""
    exact = base / relative
    if exact.is_file():
        return exact, ""
    path = base
    parts = [p for p in relative.split("/") if p not in ("", ".")]
    for i, part in enumerate(parts):
        if part == ".." or (path / part).exists():
            path = path / part
            continue
        try:
            match = next((e for e in path.iterdir() if e.name.lower() == part.lower()), None)
        except OSError:
            match = None
        if match is None:
            return None, "/".join(parts[:i + 1]) if i < len(parts) - 1 else ""
        path = match
    return (path, "") if path.is_file() else (None, "")


def _span_at(source: SourceFile, offset: int, length: int = 1) -> Span:
    line = source.text.count("\n", 0, offset) + 1
    column = offset - (source.text.rfind("\n", 0, offset) + 1) + 1
    return Span(source.path, line, column, line, column + max(length, 1))


def is_source(path: Path) -> bool:
    """Whether the file `path` is a source a directory stands for (see the docstring)."""
    suffix = path.suffix.lower()
    if suffix in ST_SUFFIXES:
        return True
    if suffix != plcopen.SUFFIX:
        return False
    try:
        with path.open("rb") as f:
            head = f.read(4096).decode("utf-8", "replace")
    except OSError:
        return False
    if path.name.lower().endswith(_NATIVE_SUFFIX) and object_files.is_native_export(head):
        return True
    return plcopen.looks_like_plcopen(head)


def expand_targets(targets: Iterable[str],
                   references: Optional[list[tuple[str, Span]]] = None,
                   library_files: Optional[dict[str, str]] = None
                   ) -> tuple[list[str], list[Diagnostic]]:
    """Files named directly, plus the sources under named directories (`source_files`);
    the libraries the TwinCAT project files reference are added to `references`, the
    files of TwinCAT library projects among them to `library_files` (file -> library)."""
    paths: list[str] = []
    diags: list[Diagnostic] = []
    for target in targets:
        p = Path(target)
        if p.is_file() and p.suffix.lower() == twincat.PROJECT_SUFFIX:
            files, project_diags = _project_listing(p, references, library_files)
            diags.extend(project_diags)
            paths.extend(sorted(set(files or ())))
        elif p.is_dir():
            found, found_diags = _sources_under(p, references, library_files)
            diags.extend(found_diags)
            if not found and not found_diags:
                diags.append(error("E004", Span(target, 1, 1, 1, 1),
                                   f"this directory holds no sources: no {_KINDS}"))
            paths.extend(found)
        else:
            paths.append(target)
    return paths, diags


def load_program(targets: Iterable[str], defines: Optional[Defines] = None, *,
                 strict: bool = False, stubs: Optional[dict[str, str]] = None,
                 libraries: Iterable[Any] = (), builtin_tcunit: bool = False,
                 target: Optional[str] = None) -> LoadResult:
    """Parse every file and check them together as one program (files may refer to each
    other's declarations). All diagnostics of all files are collected. `defines` are the
    compiler definitions every file's conditional pragmas see; `strict` the strict IEC
    reading of types (`[project] strict = true`); `stubs` the library stubs read with
    them (`[project] stubs`: file -> library; see `stubs`), whose warnings are not shown;
    `libraries` the vendor libraries the project names besides its `.plcproj`'s
    references (`[project] libraries`: names, or (name, where) pairs; see
    `st_runtime.libraries`); `builtin_tcunit` puts TcUnit's own source aside for stplc's
    TcUnit (`libraries.tcunit_source`: what `stplc test` runs TcUnit suites with);
    `target` the memory layout (`[project] target`: "x64", the default, or the 32-bit
    "x86" / "arm32"; `types.TARGETS`; ValueError for another name)."""
    target_kind = find_target(target)
    stubs = stubs or {}
    references: list[tuple[str, Optional[Span]]] = [
        (lib, None) if isinstance(lib, str) else lib for lib in libraries]
    # A TwinCAT library project given as a source (a solution's library beside the
    # project that references it, as its test project does): its files answer the
    # references to it, under its namespace.
    library_files: dict[str, str] = {}
    paths, diags = expand_targets(targets, references, library_files)
    paths += [path for path in stubs if path not in paths]
    # A file named twice (directly, and under a folder or project named too) is read once.
    seen: set[Path] = set()
    unique: list[str] = []
    for p in paths:
        resolved = Path(p).resolve()
        if resolved not in seen:
            seen.add(resolved)
            unique.append(p)
    paths = unique
    result = LoadResult(diagnostics=diags)
    units: list[CompilationUnit] = []
    task_files: list[SourceFile] = []
    members: list[tuple[str, Any, Span]] = []      # (owner, member, where) of member files
    for path in paths:
        if path.lower().endswith(twincat.TASK_SUFFIX):
            try:
                task_files.append(read_source(path))
                result.sources[path] = task_files[-1]
            except SourceError as exc:
                result.diagnostics.append(error(exc.code, exc.span, exc.message))
            continue
        source, unit, file_diags = _parse(path, defines, members)
        if source is not None:
            result.sources[path] = source
        result.diagnostics.extend(file_diags)
        if unit is not None:
            units.append(unit)
    if members:
        result.diagnostics.extend(_attach_members(units, members))
    if builtin_tcunit:
        units, replaced = without_tcunit_source(units)
        if replaced and not any(ref[0].strip().upper() == "TCUNIT" for ref in references):
            references.append(("TcUnit", None))
    declared = any(isinstance(item, ConfigDecl) for unit in units for item in unit.items)
    if task_files and not declared:
        # TwinCAT's tasks, for a project that declares no CONFIGURATION of its own
        unit, task_diags = twincat.task_configuration(task_files)
        result.diagnostics.extend(task_diags)
        if unit is not None:
            units.append(unit)
    as_source = {library.upper() for library in library_files.values()}
    folders, library_diags = select_libraries(
        [ref for ref in references if ref[0].strip().upper() not in as_source])
    result.diagnostics.extend(library_diags)
    if folders and units:
        result.sources.update(library_sources(folders))
        units = library_units(folders, units) + units
    service = library_service_stubs(folders)
    if units:
        with target_scope(target_kind), deep_recursion():
            try:
                program, check_diags = check(units, strict=strict,
                                             namespaces=library_namespaces(
                                                 references, {**library_files, **stubs}))
            except RecursionError:
                depth, where = deepest(units)
                result.diagnostics.append(error("E090", where, too_deep_message(depth)))
                return result
        result.diagnostics.extend(check_diags)
        if not result.errors:
            result.program = program
            program.stubs = dict(stubs, **service)
            program.target = target_kind.name
    if stubs or service:
        hidden = dict(stubs, **service)
        result.diagnostics = [d for d in result.diagnostics if keep_diagnostic(d, hidden)]
    return result


def _parse(path: str, defines: Optional[Defines], members: list[tuple[str, Any, Span]]
           ) -> tuple[Optional[SourceFile], Optional[CompilationUnit], list[Diagnostic]]:
    """Read and parse one file; a CODESYS per-object file is read as its layout says (a
    member file's member goes to `members`, its unit is None). E009 for a file that
    holds no ST (a TwinCAT text list..., a CODESYS native export)."""
    lower = path.lower()
    kind = twincat.NO_ST.get(Path(lower).suffix)
    if kind is not None and Path(path).is_file():
        return None, None, [error("E009", Span(path, 1, 1, 1, 2),
                                  f"a TwinCAT {kind} holds no Structured Text: stplc reads "
                                  ".TcPOU, .TcDUT, .TcGVL, .TcIO, .TcTLEO and .TcTTO files")]
    if not lower.endswith((".st", plcopen.SUFFIX, *object_files.SUFFIXES)):
        return parse_file(path, defines, keep_partial=True)
    try:
        source = read_source(path)
    except SourceError as exc:
        return None, None, [error(exc.code, exc.span, exc.message)]
    if lower.endswith(plcopen.SUFFIX):
        native = object_files.native_export(source.text)
        if native is not None:
            return source, None, [error("E009", _span_at(source, native[0]), native[1])]
        unit, diags = parse_source(source, defines, keep_partial=True)
        return source, unit, diags
    layout = object_files.object_text(path, source.text)
    if layout is None:
        unit, diags = parse_source(source, defines, keep_partial=True)
        return source, _named_list(unit, path), diags
    unit, diags = parse_source(SourceFile(path, layout.text, source.encoding), defines,
                               keep_partial=True)
    if layout.owner is None:
        return source, unit, diags
    diags = object_files.shift_lines(diags, -1)
    member = object_files.member_of(unit) if unit is not None else None
    if member is not None:
        member = object_files.shift_lines(member, -1)
        members.append((layout.owner, member, member.span))
    elif not diags:
        diags.append(error("E009", Span(path, 1, 1, 1, 2),
                           f"this file should hold one {layout.kind} of {layout.owner}"))
    return source, None, diags


def _named_list(unit: Optional[CompilationUnit], path: str) -> Optional[CompilationUnit]:
    """A global variable list kept as an object file of its own (a file holding only
    VAR_GLOBAL blocks that is a CODESYS `.gvl`, or whose list is `{attribute
    'qualified_only'}`) named after the file (`GVL_Main.st` is the list GVL_Main), as
    CODESYS names the object."""
    if unit is None or not unit.items or \
            not all(isinstance(i, GlobalVarDecl) and i.namespace is None for i in unit.items):
        return unit
    qualified = any("attribute 'qualified_only'" in p.replace('"', "'")
                    for item in unit.items for p in item.pragmas)
    if not (qualified or path.lower().endswith(".gvl")):
        return unit
    name = Path(path).name.split(".")[0]
    if not name.isidentifier():
        return unit
    return replace(unit, items=tuple(replace(i, namespace=name) for i in unit.items))


def _attach_members(units: list[CompilationUnit], members: list[tuple[str, Any, Span]]
                    ) -> list[Diagnostic]:
    """Attach every member file's member to its owner (a POU or an interface), wherever
    it is declared; E009 for a member whose owner is declared nowhere."""
    diags: list[Diagnostic] = []
    where: dict[str, tuple[int, int]] = {}
    for u, unit in enumerate(units):
        for i, item in enumerate(unit.items):
            if isinstance(item, (PouDecl, InterfaceDecl)):
                where.setdefault(item.name.upper(), (u, i))
    unparsed = {name.upper() for unit in units for name in unit.unparsed}
    for owner, member, span in members:
        found = where.get(owner.upper())
        if found is None:
            if owner.upper() not in unparsed:
                diags.append(error("E009", span, f"{member.name} is a member of {owner} (by "
                                   f"its file's name), and no POU {owner} is declared"))
            continue
        u, i = found
        unit = units[u]
        items = list(unit.items)
        items[i] = object_files.attach(items[i], member)
        units[u] = replace(unit, items=tuple(items))
    return diags
