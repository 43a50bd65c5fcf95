"""Shared helpers for the test suite."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

from st_runtime.frontend.parser import parse_text
from st_runtime.semantics.checker import check

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "corpus"
EXPECT = re.compile(r"//\s*expect:\s*((?:[EW]\d{3}\s*)+)")
_PYCACHE: list[str] = []


def pytest_configure(config):
    """The suite's child processes (the `stplc` of the CLI tests and of the doc snippets,
    several hundred) share one bytecode cache in a temporary directory outside the
    repository, even where the environment asks Python not to write bytecode
    (PYTHONDONTWRITEBYTECODE): a speed trick that spares each of them compiling every
    module of st_runtime from source again, about half a second a process."""
    _PYCACHE.append(tempfile.mkdtemp(prefix="stplc-test-pycache-"))
    os.environ.pop("PYTHONDONTWRITEBYTECODE", None)
    os.environ["PYTHONPYCACHEPREFIX"] = _PYCACHE[-1]


def pytest_unconfigure(config):
    """Remove the shared bytecode cache."""
    while _PYCACHE:
        shutil.rmtree(_PYCACHE.pop(), ignore_errors=True)


def fmu_builder():
    """tests/fmu/build.py, the builder of the test suite's tank FMUs, imported by path
    (tests/ is no package) once per session."""
    import importlib.util
    import sys

    if "tank_fmu_build" not in sys.modules:
        spec = importlib.util.spec_from_file_location("tank_fmu_build",
                                                      ROOT / "tests" / "fmu" / "build.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module      # dataclasses look their module up
        spec.loader.exec_module(module)
    return sys.modules["tank_fmu_build"]


def copy_winder_without_scenarios(target: Path) -> Path:
    """A copy of programs/winder at `target` with no tests of its own: an empty
    scenarios/ directory, no default scenario, no ST unit tests (its tests/ and their
    sources), nor the paper-method configuration, whose scenario lives there."""
    shutil.copytree(ROOT / "programs" / "winder", target,
                    ignore=shutil.ignore_patterns("scenarios", "paper_method", "tests"))
    (target / "scenarios").mkdir()
    project_file = target / "stplc.toml"
    text = re.sub(r'(?m)^scenario = ".*"\n', "", project_file.read_text())
    project_file.write_text(re.sub(r',\s*"tests/[^"]*"', "", text))
    return target


def diagnose(text: str, path: str = "test.st"):
    """Parse and check ST text; all diagnostics (parse errors stop before checking)."""
    unit, diags = parse_text(text, path)
    if unit is None:
        return diags
    _, check_diags = check([unit])
    return check_diags


def codes(text: str, errors_only: bool = False) -> list[str]:
    """The diagnostic codes for ST text, in order of position."""
    return [d.code for d in sorted(diagnose(text), key=lambda d: (d.span.line, d.span.column))
            if d.is_error or not errors_only]


def expectations(raw: str) -> set[tuple[int, str]]:
    """The (line, code) pairs announced by `// expect: CODE` comments in a corpus file."""
    found = set()
    for number, line in enumerate(raw.splitlines(), 1):
        m = EXPECT.search(line)
        if m:
            found.update((number, code) for code in m.group(1).split())
    return found


@pytest.fixture
def st_codes():
    """The `codes` helper as a fixture."""
    return codes


@pytest.fixture
def stplc_here(capsys, monkeypatch):
    """`stplc ARGS` run inside the test's own process: `st_runtime.cli.main`, the function
    the console script and `python -m st_runtime` call, from `cwd` (the repository root
    unless told), as a CompletedProcess of its exit status, stdout and stderr. About a
    tenth of the cost of a child process, for tests whose contract is the command's
    output and exit status; the tests of the process as a user starts it keep
    `subprocess`. An exception out of `main` fails the test (a child would print a
    traceback)."""
    from st_runtime.cli import main

    def run(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
        capsys.readouterr()
        monkeypatch.chdir(cwd)
        try:
            status = main(list(args))
        except SystemExit as exit:
            status = exit.code if isinstance(exit.code, int) else (0 if exit.code is None else 1)
        out, err = capsys.readouterr()
        return subprocess.CompletedProcess(["stplc", *args], status, out, err)

    return run


DEADLINE_S = 20.0
"""How long a test waits for what it expects before it fails (a loaded CI machine)."""


def wait_until(condition, what: str, deadline_s: float = DEADLINE_S):
    """Poll `condition` until it holds (its value returned), failing after the deadline:
    a condition with a deadline, never a fixed sleep."""
    import time

    end = time.monotonic() + deadline_s
    while True:
        value = condition()
        if value:
            return value
        if time.monotonic() > end:
            pytest.fail(f"{what}: not within {deadline_s:g} s")
        time.sleep(0.01)


def channel_fault_scenario(path: Path, fault: str) -> Path:
    """A one-second scenario at `path` whose one action is `channel = {fault}` at 0 s:
    the form the tests of a channel fault's mistakes write."""
    path.write_text(f"""
[scenario]
duration = "T#1s"
[[action]]
at = "T#0s"
channel = {fault}
[[expect]]
kind = "no_fault"
""", encoding="utf-8")
    return path
