"""From paths on disk to a checked program: the front half of the pipeline, in one call."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Optional

from .diagnostics import Diagnostic, error
from .frontend.ast import CompilationUnit, ConfigDecl
from .frontend.conditional import Defines
from .frontend import twincat
from .frontend.parser import parse_file
from .semantics.checker import CheckedProgram, check
from .source import SourceError, SourceFile, Span, read_source

# What a directory's ST sources are: ST text, CODESYS 2.3 exports, TwinCAT 3 objects
# and task objects.
ST_SUFFIXES = (".st", ".exp", *twincat.SUFFIXES, twincat.TASK_SUFFIX)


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


def expand_targets(targets: Iterable[str]) -> tuple[list[str], list[Diagnostic]]:
    """Files named directly, plus the ST files (`*.st`, `*.EXP`, TwinCAT's `*.TcPOU`,
    `*.TcDUT`, `*.TcGVL`, `*.TcIO`) under named directories."""
    paths: list[str] = []
    diags: list[Diagnostic] = []
    for target in targets:
        p = Path(target)
        if p.is_dir():
            found = sorted(str(f) for f in p.rglob("*") if f.is_file()
                           and f.suffix.lower() in ST_SUFFIXES)
            if not found:
                diags.append(error("E004", Span(target, 1, 1, 1, 1),
                                   "this directory holds no ST files (.st, .EXP, or "
                                   "TwinCAT's .TcPOU, .TcDUT, .TcGVL, .TcIO, .TcTTO)"))
            paths.extend(found)
        else:
            paths.append(target)
    return paths, diags


def load_program(targets: Iterable[str], defines: Optional[Defines] = None) -> LoadResult:
    """Parse every file and check them together as one program (files may refer to each
    other's declarations). All diagnostics of all files are collected. `defines` are the
    compiler definitions every file's conditional pragmas see."""
    paths, diags = expand_targets(targets)
    result = LoadResult(diagnostics=diags)
    units: list[CompilationUnit] = []
    task_files: list[SourceFile] = []
    for path in paths:
        if path.lower().endswith(twincat.TASK_SUFFIX):
            try:
                task_files.append(read_source(path))
                result.sources[path] = task_files[-1]
            except SourceError as exc:
                result.diagnostics.append(error(exc.code, exc.span, exc.message))
            continue
        source, unit, file_diags = parse_file(path, defines)
        if source is not None:
            result.sources[path] = source
        result.diagnostics.extend(file_diags)
        if unit is not None:
            units.append(unit)
    declared = any(isinstance(item, ConfigDecl) for unit in units for item in unit.items)
    if task_files and not declared:
        # TwinCAT's tasks, for a project that declares no CONFIGURATION of its own
        unit, task_diags = twincat.task_configuration(task_files)
        result.diagnostics.extend(task_diags)
        if unit is not None:
            units.append(unit)
    if units:
        program, check_diags = check(units)
        result.diagnostics.extend(check_diags)
        if not result.errors:
            result.program = program
    return result
