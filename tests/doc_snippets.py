"""The runnable snippets of the documentation (README.md and docs/*.md), read from the
Markdown itself, and how to run them; `tests/test_docs.py` runs them all.

A fenced block is a snippet when its info string names a shell (`sh`, `bash`, `console`,
`shell`) or Python (`python`, `pycon`). In a shell block, a line starting with `$ ` is a
command and the lines after it, up to the next `$ ` or the fence, are its expected output;
a block with no `$ ` prompt holds one command per line (`#` comment lines aside), with no
output compared. A line ending in `\\` continues on the next. In an expected output,
`...` stands for any text within a line, and a line holding only `...` for any number of
lines; everything else compares exactly, after trailing whitespace is stripped. A Python
block runs as a script; one whose first line starts with `>>>` (or a `pycon` block) is a
doctest (ELLIPSIS on).

HTML comment lines right before the opening fence (GitHub does not render them) say how
a block is treated; `MARKERS` lists them. docs/contributing.md is the user's guide to all
of this.

`python tests/doc_snippets.py PAGE.md` prints what each command of a page prints now,
for writing a page's expected outputs (check them against the text before pasting).
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import textwrap
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Optional

ROOT = Path(__file__).resolve().parent.parent

SHELL = {"sh", "bash", "console", "shell"}
PYTHON = {"python", "pycon"}

MARKERS = {
    "illustrative": "the block is not run; the reason after the word is reported",
    "continue": "the block runs after the one before it, in the same directory",
    "ci": "set-up commands: installs and the whole suite are .ci/run's; the rest runs",
    "same-as": "the block's text is the whole of the file named after the word",
    "part-of": "the block's lines stand, in one run, in the file named after the word",
}

# What the `ci` marker leaves to .ci/run: package installs and the whole test suite.
CI_PARTS = re.compile(r"^(python3? -m )?(pip|pytest)\b")

FENCE = re.compile(r"^(?P<indent>\s*)(?P<fence>`{3,}|~{3,})\s*(?P<info>[^`\s]*)[^`]*$")
MARKER = re.compile(r"^\s*<!--\s*doc-test:\s*(?P<kind>[\w-]+)\s*(?P<arg>.*?)\s*-->\s*$")
BEGIN = "@@doc-test:begin:{}@@"
END = re.compile(r"\n?@@doc-test:end:(\d+):(\d+)@@\n")
TIMEOUT_S = 120


@dataclass(frozen=True)
class Block:
    """A fenced block of a Markdown page: its language (the info string's first word),
    its text without the fence and the indentation, and the markers before it."""
    page: str                   # relative to the repository, e.g. "docs/running.md"
    line: int                   # the opening fence's line, 1-based
    language: str
    text: str
    markers: tuple[tuple[str, str], ...] = ()

    @property
    def where(self) -> str:
        return f"{self.page}:{self.line}"

    def marker(self, kind: str) -> Optional[str]:
        """The argument of the marker `kind` (possibly ""), None without it."""
        for k, arg in self.markers:
            if k == kind:
                return arg
        return None


@dataclass(frozen=True)
class Command:
    """A shell command of a block, the line it starts on, and the output the page shows
    for it (None: a block without prompts, whose output is not compared)."""
    line: int
    text: str
    expected: Optional[tuple[str, ...]]


@dataclass
class Chain:
    """Blocks that run one after the other in one directory: a block and those marked
    `continue` after it."""
    blocks: list[Block] = field(default_factory=list)

    @property
    def where(self) -> str:
        return self.blocks[0].where


def pages() -> list[Path]:
    """The documentation pages whose snippets are run: README.md and docs/*.md."""
    return [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def relative(path: Path) -> str:
    """A page's name as the tests report it: relative to the repository when in it."""
    path = path.resolve()
    return path.relative_to(ROOT).as_posix() if path.is_relative_to(ROOT) else str(path)


def blocks(path: Path) -> list[Block]:
    """Every fenced block of a page, in order."""
    found: list[Block] = []
    lines = path.read_text(encoding="utf-8").splitlines()
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, fence = len(m["indent"]), m["fence"]
        start = i
        markers = []
        j = start - 1
        while j >= 0 and (not lines[j].strip() or MARKER.match(lines[j])):
            mm = MARKER.match(lines[j])
            if mm:
                markers.insert(0, (mm["kind"], mm["arg"]))
            elif markers:
                break
            j -= 1
        body = []
        i += 1
        while i < len(lines):
            closing = lines[i].strip()
            if closing.startswith(fence) and set(closing) == {fence[0]}:
                break
            line = lines[i]
            body.append(line[min(indent, len(line) - len(line.lstrip(" "))):])
            i += 1
        found.append(Block(relative(path), start + 1, m["info"].lower(),
                           "\n".join(body) + ("\n" if body else ""), tuple(markers)))
        i += 1
    return found


def commands(block: Block) -> list[Command]:
    """The commands of a shell block, with the outputs the page shows for them."""
    lines = block.text.splitlines()
    prompted = any(line.startswith("$ ") or line == "$" for line in lines)
    result: list[Command] = []
    i = 0
    while i < len(lines):
        line = lines[i]
        number = block.line + 1 + i
        if prompted and not line.startswith("$"):
            raise ValueError(f"{block.page}:{number}: output before the first `$ ` command")
        if not prompted and (not line.strip() or line.lstrip().startswith("#")):
            i += 1
            continue
        text = line[2:] if prompted else line
        while text.endswith("\\") and i + 1 < len(lines):
            i += 1
            text += "\n" + lines[i]
        i += 1
        expected = None
        if prompted:
            output = []
            while i < len(lines) and not (lines[i].startswith("$ ") or lines[i] == "$"):
                output.append(lines[i])
                i += 1
            expected = tuple(_trimmed(output))
        result.append(Command(number, text, expected))
    return result


def ci_split(command: Command) -> tuple[list[str], Optional[Command]]:
    """A set-up command of a `ci` block: the parts joined by `&&` that .ci/run runs
    (installs, the whole suite) and the command that is left to run here, if any."""
    parts = [p.strip() for p in command.text.split("&&")]
    left = [p for p in parts if CI_PARTS.match(p)]
    rest = [p for p in parts if not CI_PARTS.match(p)]
    return left, (Command(command.line, " && ".join(rest), command.expected) if rest else None)


def chains(paths: Optional[list[Path]] = None) -> list[Chain]:
    """The runnable snippets of the pages, each `continue` block joined to the chain of
    the block before it. Illustrative blocks are left out (see `illustrative`)."""
    result: list[Chain] = []
    for path in paths or pages():
        last: Optional[Chain] = None
        for block in blocks(path):
            if block.language not in SHELL | PYTHON:
                continue
            if block.marker("illustrative") is not None:
                last = None
                continue
            if block.marker("continue") is not None:
                if last is None:
                    raise ValueError(f"{block.where}: `continue` with no runnable block before it")
                last.blocks.append(block)
                continue
            last = Chain([block])
            result.append(last)
    return result


def illustrative(paths: Optional[list[Path]] = None) -> list[tuple[Block, str]]:
    """The snippets marked illustrative, with their reasons."""
    return [(b, b.marker("illustrative") or "illustrative")
            for path in paths or pages() for b in blocks(path)
            if b.language in SHELL | PYTHON and b.marker("illustrative") is not None]


def left_to_ci(paths: Optional[list[Path]] = None) -> list[tuple[Block, Command, str]]:
    """The parts of `ci` blocks' commands that .ci/run runs instead of the doc tests."""
    return [(b, c, part) for path in paths or pages() for b in blocks(path)
            if b.language in SHELL and b.marker("ci") is not None
            for c in commands(b) for part in ci_split(c)[0]]


# --------------------------------------------------------------------------- running

def prepare(directory: Path) -> Path:
    """A working directory in which the pages' relative paths work as they do in the
    repository: copies of its programs, tests, benchmarks and docs (so that nothing a
    snippet writes lands in the repository), the README and the project file. The code
    itself (st_runtime, plant) is the installed package's."""
    directory.mkdir(parents=True, exist_ok=True)
    ignore = shutil.ignore_patterns("__pycache__", ".pytest_cache", "*.pyc", ".hypothesis")
    for name in ("programs", "tests", "benchmarks", "docs"):
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, directory / name, ignore=ignore, symlinks=True)
    for name in ("README.md", "pyproject.toml"):
        shutil.copy2(ROOT / name, directory / name)
    return directory


def environment(tmp: Path) -> dict[str, str]:
    """What a snippet runs with: this interpreter's `python` and `stplc` first on PATH,
    unbuffered Python (stdout and stderr interleave as on a terminal), an 80-column
    console, matplotlib without a display, and a temporary directory of its own. (Under
    pytest the snippets also share the suite's bytecode cache: see tests/conftest.py.)"""
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    env.update(PYTHONUNBUFFERED="1", PYTHONIOENCODING="utf-8", MPLBACKEND="Agg",
               COLUMNS="80", LINES="24", TMPDIR=str(tmp), LC_ALL="C.UTF-8")
    for name in ("PYTEST_CURRENT_TEST", "PYTEST_ADDOPTS", "PYTEST_XDIST_WORKER"):
        env.pop(name, None)
    return env


@dataclass
class Outcome:
    """What running one command gave: its exit status (None: it never finished) and
    everything it printed, stdout and stderr together."""
    command: Command
    block: Block
    status: Optional[int]
    output: str


def run_shell(todo: list[tuple[Block, Command]], cwd: Path, env: dict[str, str],
              timeout_s: float = TIMEOUT_S) -> list[Outcome]:
    """Run the commands with bash in `cwd`, one shell for them all (as a reader types
    them into one terminal), each with `pipefail`; stderr goes where stdout goes."""
    script = ["exec 2>&1", "set -o pipefail", f"cd {shlex.quote(str(cwd))}"]
    for n, (_, command) in enumerate(todo):
        script += [f"printf '%s\\n' '{BEGIN.format(n)}'", command.text,
                   f"printf '\\n@@doc-test:end:{n}:%d@@\\n' \"$?\""]
    process = subprocess.Popen(["bash", "-c", "\n".join(script)], cwd=cwd, env=env,
                               stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, start_new_session=True)
    try:
        raw, _ = process.communicate(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        raw, _ = process.communicate()
    text = raw.decode("utf-8", errors="replace")
    outcomes = []
    for n, (block, command) in enumerate(todo):
        begin = text.find(BEGIN.format(n) + "\n")
        if begin < 0:
            outcomes.append(Outcome(command, block, None, ""))
            continue
        rest = text[begin + len(BEGIN.format(n)) + 1:]
        end = END.search(rest)
        if end is None or int(end[1]) != n:
            outcomes.append(Outcome(command, block, None, rest))
            continue
        outcomes.append(Outcome(command, block, int(end[2]), rest[:end.start()]))
    return outcomes


DOCTEST_DRIVER = textwrap.dedent("""\
    import doctest, sys
    path, page, line = sys.argv[1], sys.argv[2], int(sys.argv[3])
    text = open(path, encoding="utf-8").read()
    test = doctest.DocTestParser().get_doctest(text, {"__name__": "__main__"}, page, page, line)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test)
    sys.exit(1 if runner.failures else 0)
    """)


def is_doctest(block: Block) -> bool:
    return block.language == "pycon" or block.text.lstrip().startswith(">>>")


def run_python(block: Block, cwd: Path, env: dict[str, str],
               timeout_s: float = TIMEOUT_S) -> Outcome:
    """Run a Python block in a fresh interpreter in `cwd`: as a script (its line numbers
    are the page's), or as a doctest."""
    # Named after the page, so that a traceback reads `File ".../README.md", line 12`.
    script = cwd / ".doc-snippets" / block.page
    script.parent.mkdir(parents=True, exist_ok=True)
    if is_doctest(block):
        script.write_text(block.text, encoding="utf-8")
        argv = [sys.executable, "-c", DOCTEST_DRIVER, str(script), block.page, str(block.line)]
    else:
        script.write_text("\n" * block.line + block.text, encoding="utf-8")
        argv = [sys.executable, str(script)]
    try:
        done = subprocess.run(argv, cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                              capture_output=True, timeout=timeout_s)
        output = (done.stdout + done.stderr).decode("utf-8", errors="replace")
        status: Optional[int] = done.returncode
    except subprocess.TimeoutExpired as exc:
        output, status = str(exc), None
    finally:
        script.unlink(missing_ok=True)
    return Outcome(Command(block.line + 1, block.text, None), block, status, output)


# --------------------------------------------------------------------------- comparing

def _trimmed(lines: list[str]) -> list[str]:
    out = [line.rstrip() for line in lines]
    while out and not out[-1]:
        out.pop()
    return out


def _line_pattern(expected: str) -> re.Pattern:
    return re.compile(".*".join(re.escape(part) for part in expected.split("...")), re.S)


def output_matches(expected: tuple[str, ...], actual: str) -> bool:
    """Whether a command's output is what the page shows: `...` matches any text within
    a line, a line of `...` alone any number of lines; the rest compares exactly."""
    got = _trimmed(actual.splitlines())
    want = list(expected)
    patterns = [_line_pattern(line) for line in want]

    @lru_cache(maxsize=None)
    def match(i: int, j: int) -> bool:
        if i == len(want):
            return j == len(got)
        if want[i] == "...":
            return any(match(i + 1, k) for k in range(j, len(got) + 1))
        return j < len(got) and patterns[i].fullmatch(got[j]) is not None and match(i + 1, j + 1)

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 4 * (len(want) + len(got)) + 100))
    return match(0, 0)


def actual_lines(output: str) -> list[str]:
    return _trimmed(output.splitlines())


def main(argv: list[str]) -> int:
    """Print what each command of the given pages prints now (for writing a page)."""
    import tempfile

    for page in argv:
        path = Path(page).resolve()
        for chain in chains([path]):
            with tempfile.TemporaryDirectory() as tmp:
                cwd = prepare(Path(tmp) / "work")
                env = environment(Path(tmp))
                for block in chain.blocks:
                    if block.language in PYTHON:
                        outcome = run_python(block, cwd, env)
                        print(f"--- {block.where} (python): status {outcome.status}")
                        print(outcome.output, end="")
                        continue
                    todo = [(block, c) for c in commands(block)]
                    if block.marker("ci") is not None:
                        todo = [(block, rest) for _, c in todo
                                if (rest := ci_split(c)[1]) is not None]
                    for outcome in run_shell(todo, cwd, env):
                        print(f"--- {block.page}:{outcome.command.line}: "
                              f"status {outcome.status}")
                        print(f"$ {outcome.command.text}")
                        print("\n".join(actual_lines(outcome.output)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
