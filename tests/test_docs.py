"""The documentation cannot go stale: every shell command and Python snippet of README.md
and docs/*.md runs here, collected from the Markdown when the tests are collected, and
its output is compared where the page shows one (tests/doc_snippets.py says how; the
user's side is docs/contributing.md). Besides: the files a page quotes are quoted as they
are, every TOML example parses, links resolve, and every command-line option and
diagnostic code is documented somewhere."""

from __future__ import annotations

import difflib
import os
import re
import subprocess
import sys
import textwrap
import tomllib
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

import doc_snippets as ds
from doc_snippets import ROOT

CHAINS = ds.chains()
# The snippets are independent processes, mostly waiting on `stplc` starting up: running
# two chains at a time (a speed trick) halves the doc tests' wall time on two free cores.
JOBS = max(1, min(2, os.cpu_count() or 1))


def _problems(chain: ds.Chain, tmp_path: Path) -> list[str]:
    """Run a chain of blocks in one fresh directory; what went wrong, if anything."""
    cwd = ds.prepare(tmp_path / "work")
    (tmp_path / "tmp").mkdir(parents=True, exist_ok=True)
    env = ds.environment(tmp_path / "tmp")
    outcomes: list[ds.Outcome] = []
    shell: list[tuple[ds.Block, ds.Command]] = []
    for block in chain.blocks:
        if block.language in ds.PYTHON:
            outcomes += ds.run_shell(shell, cwd, env) if shell else []
            shell = []
            outcomes.append(ds.run_python(block, cwd, env))
            continue
        for command in ds.commands(block):
            if block.marker("ci") is not None:
                command = ds.ci_split(command)[1]
            if command is not None:
                shell.append((block, command))
    outcomes += ds.run_shell(shell, cwd, env) if shell else []
    problems = []
    for o in outcomes:
        where = f"{o.block.page}:{o.command.line}"
        shown = o.command.text if o.block.language in ds.SHELL else "the Python block"
        if o.status is None:
            problems.append(f"{where}: `{shown}` did not finish within {ds.TIMEOUT_S} s\n"
                            f"{o.output}")
        elif o.status != 0:
            problems.append(f"{where}: `{shown}` exited with status {o.status}:\n{o.output}")
        elif o.command.expected is not None and not ds.output_matches(o.command.expected,
                                                                      o.output):
            diff = difflib.unified_diff(list(o.command.expected), ds.actual_lines(o.output),
                                        "the page", "the command", lineterm="")
            problems.append(f"{where}: `{shown}` printed something else than the page shows "
                            "(`...` matches any text in a line):\n" + "\n".join(diff))
    return problems


@pytest.fixture(scope="module")
def snippet_runs(request, tmp_path_factory):
    """The selected chains, started at once, JOBS at a time, in collection order: each
    test_snippet item then waits for its own."""
    chains = [item.callspec.params["chain"] for item in request.session.items
              if getattr(item, "originalname", None) == "test_snippet"
              and item.module is request.module]
    pool = ThreadPoolExecutor(max_workers=JOBS)
    runs = {chain.where: pool.submit(_problems, chain, tmp_path_factory.mktemp("snippet"))
            for chain in chains}
    yield runs
    pool.shutdown(wait=True, cancel_futures=True)


@pytest.mark.parametrize("chain", CHAINS, ids=[c.where for c in CHAINS])
def test_snippet(chain: ds.Chain, snippet_runs) -> None:
    """A page's commands run and print what the page shows; its Python runs."""
    problems = snippet_runs[chain.where].result()
    assert not problems, "\n\n".join(problems)


ILLUSTRATIVE = ds.illustrative()


@pytest.mark.parametrize("block, reason", ILLUSTRATIVE,
                         ids=[b.where for b, _ in ILLUSTRATIVE])
def test_illustrative_snippet(block: ds.Block, reason: str) -> None:
    """A block marked illustrative is reported, not run."""
    assert reason, f"{block.where}: say why the block is illustrative"
    pytest.skip(f"illustrative: {reason}")


LEFT_TO_CI = ds.left_to_ci()


@pytest.mark.parametrize("block, command, part", LEFT_TO_CI,
                         ids=[f"{b.page}:{c.line} ({p})" for b, c, p in LEFT_TO_CI])
def test_set_up_command(block: ds.Block, command: ds.Command, part: str) -> None:
    """An install or the whole suite, which .ci/run runs on a clean clone."""
    pytest.skip(f"run by .ci/run on a clean clone: {part}")


def test_ci_runs_the_documented_test_command() -> None:
    """The test command a page gives is, verbatim, the one .ci/run runs."""
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
    suite = [(b, c) for b, c, part in LEFT_TO_CI if re.search(r"\bpytest\b", part)]
    assert suite, "no page gives the command that runs the test suite"
    for block, command in suite:
        assert command.text in ci, (f"{block.page}:{command.line}: `{command.text}` is not "
                                    ".ci/run's command")


EXCERPTS = [b for p in ds.pages() for b in ds.blocks(p)
            if b.marker("same-as") is not None or b.marker("part-of") is not None]


@pytest.mark.parametrize("block", EXCERPTS, ids=[b.where for b in EXCERPTS])
def test_quoted_file(block: ds.Block) -> None:
    """A block that quotes a file quotes it as it is (trailing whitespace aside)."""
    whole = block.marker("same-as") is not None
    name = block.marker("same-as") if whole else block.marker("part-of")
    path = ROOT / name
    assert path.is_file(), f"{block.where}: quotes {name}, which does not exist"
    file_lines = [line.rstrip() for line in path.read_text(encoding="utf-8").splitlines()]
    quoted = [line.rstrip() for line in block.text.splitlines()]
    if whole:
        assert quoted == file_lines, "\n".join(difflib.unified_diff(
            quoted, file_lines, "the page", name, lineterm=""))
    else:
        n = len(quoted)
        assert any(file_lines[i:i + n] == quoted for i in range(len(file_lines) - n + 1)), \
            f"{block.where}: these lines do not stand together in {name}:\n{block.text}"


TOML = [b for p in ds.pages() for b in ds.blocks(p) if b.language == "toml"]


@pytest.mark.parametrize("block", TOML, ids=[b.where for b in TOML])
def test_toml_example_parses(block: ds.Block) -> None:
    try:
        tomllib.loads(block.text)
    except tomllib.TOMLDecodeError as exc:
        pytest.fail(f"{block.where}: {exc}")


def test_every_block_names_its_language() -> None:
    """An unlabelled fence could hide a command from these tests: every block says what
    it holds (`text` for output or a synopsis, `st`, `toml`, `sh`, ...)."""
    bare = [b.where for p in ds.pages() for b in ds.blocks(p) if not b.language]
    assert not bare, f"fenced blocks without a language: {bare}"


def test_markers_are_known_and_apply_to_a_block() -> None:
    problems = []
    for page in ds.pages():
        lines = page.read_text(encoding="utf-8").splitlines()
        placed = {(b.line, k) for b in ds.blocks(page) for k, _ in b.markers}
        for number, line in enumerate(lines, 1):
            m = ds.MARKER.match(line)
            if m is None:
                if line.lstrip().startswith("<!--") and "doc-test" in line:
                    problems.append(f"{ds.relative(page)}:{number}: malformed marker")
                continue
            if m["kind"] not in ds.MARKERS:
                problems.append(f"{ds.relative(page)}:{number}: unknown marker {m['kind']!r}")
            elif not any(k == m["kind"] and start > number for start, k in placed):
                problems.append(f"{ds.relative(page)}:{number}: marker before no block")
            elif m["kind"] in ("same-as", "part-of") and not m["arg"]:
                problems.append(f"{ds.relative(page)}:{number}: {m['kind']} names no file")
    assert not problems, "\n".join(problems)


LINK = re.compile(r"\[[^\]]*\]\((?P<target>[^)\s]+)(?:\s+\"[^\"]*\")?\)")


@pytest.mark.parametrize("page", ds.pages(), ids=[ds.relative(p) for p in ds.pages()])
def test_links_resolve(page: Path) -> None:
    """Relative links (and images) lead to files of the repository, anchors to headings."""
    text = page.read_text(encoding="utf-8")
    outside_code = re.sub(r"(?ms)^\s*(```|~~~).*?^\s*\1\s*$", "", text)
    broken = []
    for m in LINK.finditer(outside_code):
        target = m["target"]
        if re.match(r"^[a-z]+:", target):
            continue
        file, _, anchor = target.partition("#")
        path = (page.parent / file).resolve() if file else page
        if not path.exists():
            broken.append(target)
        elif anchor and path.suffix == ".md" and anchor not in _anchors(path):
            broken.append(target)
    assert not broken, f"{ds.relative(page)}: broken links {broken}"


def _anchors(page: Path) -> set[str]:
    """GitHub's anchors of a page's headings."""
    result = set()
    for line in page.read_text(encoding="utf-8").splitlines():
        m = re.match(r"^#{1,6}\s+(.*)$", line)
        if m:
            slug = re.sub(r"[^\w\- ]", "", m[1].strip().lower()).replace(" ", "-")
            result.add(slug)
    return result


def _documented_text() -> str:
    return "\n".join(p.read_text(encoding="utf-8") for p in ds.pages())


def _stplc(*args: str) -> str:
    done = subprocess.run([sys.executable, "-m", "st_runtime", *args], capture_output=True,
                          text=True, timeout=60, cwd=ROOT)
    return done.stdout + done.stderr


def test_every_command_line_option_is_documented() -> None:
    """Each option that `stplc COMMAND --help` lists is named in some page."""
    docs = _documented_text()
    top = _stplc("--help")
    names = re.search(r"\{([\w,]+)\}", top)
    subcommands = names[1].split(",") if names else \
        re.findall(r"^    (\w+)\s{2,}", top, flags=re.M)
    assert subcommands, top
    missing = []
    for sub in subcommands:
        assert f"stplc {sub}" in docs, f"`stplc {sub}` is not documented"
        for option in set(re.findall(r"(?<![\w-])(--[a-z][\w-]*)", _stplc(sub, "--help"))):
            if option != "--help" and option not in docs:
                missing.append(f"stplc {sub} {option}")
    assert not missing, f"options no page names: {sorted(missing)}"


def test_every_diagnostic_code_is_in_the_table() -> None:
    """docs/diagnostics.md's table names every code that `stplc explain all` lists."""
    codes = re.findall(r"^([EW]\d{3})\s", _stplc("explain", "all"), flags=re.M)
    assert codes
    table = (ROOT / "docs" / "diagnostics.md").read_text(encoding="utf-8")
    listed = set(re.findall(r"^\|.*$", table, flags=re.M))
    missing = [c for c in codes if not any(c in row for row in listed)]
    assert not missing, f"codes missing from the table of docs/diagnostics.md: {missing}"


# --------------------------------------------------------------------------- the harness

@pytest.mark.parametrize("expected, actual, matches", [
    (("a  b",), "a  b  \n\n", True),
    (("a ... c",), "a bb c\n", True),
    (("a ... c",), "a bb d\n", False),
    (("...", "last"), "one\ntwo\nlast\n", True),
    (("first", "...", "last"), "first\nlast\n", True),
    (("first", "..."), "first\nx\ny\n", True),
    (("a",), "a\nb\n", False),
    ((), "", True),
    ((), "something\n", False),
])
def test_output_comparison(expected, actual, matches) -> None:
    assert ds.output_matches(expected, actual) is matches


def test_a_page_is_read_into_commands_outputs_and_markers(tmp_path: Path) -> None:
    page = tmp_path / "page.md"
    page.write_text(textwrap.dedent("""\
        Text.

        <!-- doc-test: illustrative needs the brake hardware -->
        ```sh
        stplc run --realtime brake/
        ```

        ```console
        $ stplc check a.st \\
            b.st
        checked 2 files: 0 errors, 0 warnings
        $ echo done
        done
        ```
        <!-- doc-test: continue -->
        ```sh
        # a comment
        ls
        ```
        """), encoding="utf-8")
    found = ds.blocks(page)
    assert [(b.line, b.language, b.markers) for b in found] == [
        (4, "sh", (("illustrative", "needs the brake hardware"),)),
        (8, "console", ()), (16, "sh", (("continue", ""),))]
    assert ds.commands(found[1]) == [
        ds.Command(9, "stplc check a.st \\\n    b.st", ("checked 2 files: 0 errors, 0 warnings",)),
        ds.Command(12, "echo done", ("done",))]
    assert ds.commands(found[2]) == [ds.Command(18, "ls", None)]


def test_the_harness_fails_on_the_snippets_that_once_were_wrong(tmp_path: Path) -> None:
    """The two snippets a new user found broken, as the README had them: a program file
    the repository does not have, and a Python API example naming an instance the
    program does not have (the winder's then, the tank's here: the winder now needs its
    project's library to load at all). Both must fail here, naming their lines."""
    page = tmp_path / "old.md"
    page.write_text(textwrap.dedent("""\
        ```console
        $ stplc run counter.st --cycles 6 --dump-json
        {"Main": {"count": 6, ...}, "GLOBALS": {"gTotal": 60}}
        ```

        ```python
        from st_runtime import load

        prog = load(["programs/tank"])
        prog.scan()
        main = prog.instance("Main")
        ```
        """), encoding="utf-8")
    old = [ds.Chain([ds.Block("README.md", b.line, b.language, b.text)])
           for b in ds.blocks(page)]
    first = _problems(old[0], tmp_path / "a")
    assert len(first) == 1 and first[0].startswith("README.md:2: `stplc run counter.st")
    assert "exited with status 1" in first[0] and "counter.st" in first[0]
    second = _problems(old[1], tmp_path / "b")
    assert len(second) == 1 and second[0].startswith("README.md:7: ")
    assert "KeyError: \"no program instance 'Main'\"" in second[0]
    assert 'README.md", line 11' in second[0]
