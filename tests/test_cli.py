"""The `stplc` command line, run as a user runs it: a separate process, once for each
contract; the further variations of a test call the same entry point in the test's
process (the `stplc_here` fixture of conftest), which checks the same output and status."""

from __future__ import annotations

import json
import re
import subprocess
import sys

from conftest import CORPUS, ROOT

LOCATED = re.compile(r"^(?P<path>[^:\n]+):(?P<line>\d+):(?P<col>\d+): error\[(?P<code>E\d{3})\]: (?P<msg>.+)$",
                     re.MULTILINE)


def stplc(*args: str, cwd=ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=60)


def test_check_clean_files_exits_0():
    r = stplc("check", str(CORPUS / "valid"))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "0 errors" in r.stdout and "Traceback" not in r.stderr


def test_check_reports_every_error_with_location_and_caret():
    path = "tests/corpus/invalid/unknown_identifier.st"
    r = stplc("check", path)
    assert r.returncode == 1
    found = LOCATED.findall(r.stdout)
    assert [(p, int(l), c) for p, l, _, c, _ in found] == [
        (path, 8, "E010"), (path, 10, "E010"), (path, 13, "E010")]
    assert "did you mean 'count'?" in r.stdout
    caret_lines = [l for l in r.stdout.splitlines() if re.fullmatch(r"\s*\|\s*\^+", l)]
    assert len(caret_lines) == 3


def test_check_several_files_as_one_program(tmp_path, stplc_here):
    (tmp_path / "types.st").write_text("TYPE Mode : (Off, Auto); END_TYPE\n")
    (tmp_path / "main.st").write_text("PROGRAM Main VAR m : Mode; END_VAR m := Auto; END_PROGRAM\n")
    assert stplc("check", str(tmp_path / "types.st"), str(tmp_path / "main.st")).returncode == 0
    assert stplc_here("check", str(tmp_path)).returncode == 0
    assert stplc_here("check", str(tmp_path / "main.st")).returncode == 1


def test_bad_inputs_end_in_located_messages_not_tracebacks(tmp_path, stplc_here):
    (tmp_path / "bin.st").write_bytes(b"\x00\xff\x10binary")
    (tmp_path / "empty.st").write_text("")
    for target, code in [(tmp_path / "missing.st", "E004"), (tmp_path / "bin.st", "E005"),
                         (tmp_path / "empty.st", "E006"), (tmp_path, "E004")]:
        if target == tmp_path:
            (tmp_path / "bin.st").unlink()
            (tmp_path / "empty.st").unlink()
        r = (stplc if code == "E005" else stplc_here)("check", str(target))
        assert r.returncode == 1, (target, r.stdout, r.stderr)
        assert f"error[{code}]" in r.stdout and "Traceback" not in r.stdout + r.stderr


def test_bad_command_lines_exit_2_with_a_message(stplc_here):
    r = stplc()
    assert r.returncode == 2 and "stplc: error:" in r.stderr
    r = stplc_here("check")
    assert r.returncode == 2 and "stplc: error:" in r.stderr
    r = stplc_here("frobnicate")
    assert r.returncode == 2 and "Traceback" not in r.stderr


def test_explain_prints_the_meaning_with_examples(stplc_here):
    r = stplc("explain", "E020")
    assert r.returncode == 0 and "Wrong:" in r.stdout and "Right:" in r.stdout
    r = stplc_here("explain", "e999")
    assert r.returncode == 2 and "unknown diagnostic code" in r.stderr
    r = stplc_here("explain", "all")
    assert r.returncode == 0 and "E001" in r.stdout and "W002" in r.stdout
    codes = [line.split()[0] for line in r.stdout.splitlines()]
    # In code order: by letter, then by number (E002 before E010, E090 before W001).
    assert codes == sorted(codes, key=lambda c: (c[0], int(c[1:]))) and len(codes) > 40
    assert codes.index("E090") < codes.index("W001")


def test_monitor_offers_only_the_options_it_honours(stplc_here):
    r = stplc_here("monitor", "--help")
    assert r.returncode == 0 and "--trace" in r.stdout and "--speed" in r.stdout
    assert "--dump-json" not in r.stdout and "--emit-python" not in r.stdout
    r = stplc_here("test", "--help")
    assert "stplc-scenarios-<user> in the" in " ".join(r.stdout.split())


def test_warnings_do_not_fail_the_check(tmp_path, stplc_here):
    p = tmp_path / "w.st"
    p.write_text("PROGRAM P VAR unused : INT; x : INT; END_VAR x := 1; END_PROGRAM\n")
    r = stplc("check", str(p))
    assert r.returncode == 0 and "warning[W002]" in r.stdout
    r = stplc_here("check", "--no-warnings", str(p))
    assert r.returncode == 0 and "W002" not in r.stdout


CONDITIONAL = """PROGRAM Main
VAR a : INT; END_VAR
{IF defined(SIMULATION)}
a := a + 100;
{ELSIF hasvalue(VARIANT, 'B')}
a := a + 20;
{END_IF}
a := a + 1;
END_PROGRAM
"""


def test_define_options_choose_the_compiled_branch(tmp_path, stplc_here):
    p = tmp_path / "cond.st"
    p.write_text(CONDITIONAL)
    for options, a in [((), 1), (("--define", "SIMULATION"), 101), (("-D", "simulation"), 101),
                       (("-D", "VARIANT=B"), 21), (("-D", "VARIANT=b"), 1)]:
        r = (stplc if not options else stplc_here)("run", str(p), "--dump-json", *options)
        assert r.returncode == 0, r.stderr
        assert json.loads(r.stdout)["Main"]["a"] == a, options


def test_check_sees_the_defines_and_skips_inactive_code(tmp_path, stplc_here):
    p = tmp_path / "cond.st"
    p.write_text(CONDITIONAL.replace("a := a + 100;", "a := undefined_thing + ;"))
    r = stplc("check", str(p))
    assert r.returncode == 0 and "0 errors" in r.stdout, r.stdout
    r = stplc_here("check", str(p), "--define", "SIMULATION")
    assert r.returncode == 1 and f"{p}:4:" in r.stdout and "error[E001]" in r.stdout


def test_malformed_defines_and_directives_are_reported(stplc_here):
    for command in ("check", "run"):
        r = stplc_here(command, "--define", "1X", "tests/engine/conditional_compilation.st")
        assert r.returncode == 2 and "'1X' is not NAME or NAME=VALUE" in r.stderr, r.stderr
    r = stplc("run", "tests/corpus/invalid/conditional_pragmas.st")
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert "conditional_pragmas.st:20:1: error[E008]: {END_IF} without {IF}" in r.stderr
