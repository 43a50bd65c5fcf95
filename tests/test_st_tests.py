"""ST unit tests ({attribute 'test'} POUs) and `stplc test` on them: assertions,
scan limits, skips, faults, -k, JUnit output; the failing tests fail by design."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import ROOT, copy_winder_without_scenarios
from st_runtime.frontend.literals import escape_controls, string_literal
from st_runtime.loader import load_program
from st_runtime.runtime.program import load
from st_runtime.st_tests import StTestError, discover, run_files, run_test
from st_runtime.testing import (_trace_names, collect, select, summary_line, CaseResult,
                                Case)

UNIT = ROOT / "tests" / "st_unit"
COUNTER = str(UNIT / "counter.st")
PASSING = str(UNIT / "test_counter.st")
FAILING = str(UNIT / "failing.st")


def stplc(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=60)


def by_name(outcomes):
    return {o.test.name: o for o in outcomes}


def test_passing_tests_pass_and_stop_at_test_finished():
    out = by_name(run_files([COUNTER, PASSING]))
    assert out["TestScaleFullRange"].status == "passed"
    assert out["TestScaleFullRange"].cycles == 1            # default: one scan
    assert out["TestCounterSaturates"].cycles == 20         # TEST_FINISHED at scan 20
    assert out["TestCounterSaturates"].finished
    timer = out["TestTimerInVirtualTime"]
    assert (timer.status, timer.cycles) == ("passed", 11)   # TON 100 ms at 10 ms per scan
    assert out["TestSkipped"].status == "skipped"
    assert out["TestSkipped"].cycles == 0


def test_every_failed_assertion_is_recorded_with_location_and_values():
    out = by_name(run_files([COUNTER, FAILING]))
    every = out["TestEveryAssertionFails"]
    assert every.status == "failed"
    seen = [(f.span.line, f.assertion, f.expected, f.actual, f.message) for f in every.failures]
    assert seen == [
        (11, "ASSERT_TRUE", "TRUE", "FALSE", "true fails"),
        (12, "ASSERT_FALSE", "FALSE", "TRUE", "false fails"),
        (13, "ASSERT_EQUAL", "4", "3", "int fails"),
        (14, "ASSERT_EQUAL", "'abd'", "'abc'", "string fails"),
        (15, "ASSERT_EQUAL", "E_Mode#Fault", "E_Mode#Idle", "enum fails"),
        (16, "ASSERT_EQUAL", "T#2s", "T#1s500ms", "time fails"),
        (17, "ASSERT_EQUAL", "16#FF00", "16#FF", "word fails"),
        (18, "ASSERT_NEAR", "0.25 ± 0.1", "0.5", "near fails"),
        (19, "ASSERT_EQUAL", "TRUE", "FALSE", "bool fails"),
    ]
    assert all(f.span.file.endswith("failing.st") for f in every.failures)
    assert every.problems()[0].endswith(
        "failing.st:11:1: ASSERT_TRUE failed: expected TRUE, actual FALSE (true fails)")


def test_a_failed_assertion_does_not_stop_the_test():
    third = by_name(run_files([COUNTER, FAILING]))["TestFailsOnThirdScan"]
    assert third.status == "failed"
    assert third.cycles == 5                 # ran on to its test_cycles
    assert [f.span.line for f in third.failures] == [29]


def test_a_fault_fails_the_test_with_its_location():
    faults = by_name(run_files([COUNTER, FAILING]))["TestFaults"]
    assert faults.status == "failed"
    assert faults.fault.endswith("failing.st:38:7: fault: array index 4 is out of range "
                                 "for 'table' (1..3)")


def test_each_test_gets_a_fresh_instance_and_time_from_zero(tmp_path):
    src = tmp_path / "fresh.st"
    src.write_text("""
VAR_GLOBAL runs : INT; END_VAR
{attribute 'test'}
FUNCTION_BLOCK TestA
VAR n : INT; t : TON; END_VAR
n := n + 1; runs := runs + 1;
t(IN := TRUE, PT := T#1s);
ASSERT_EQUAL(1, n, 'fresh instance');
ASSERT_EQUAL(T#0s, t.ET, 'time starts at zero');
END_FUNCTION_BLOCK
""")
    program = load([str(src)])
    test = discover(program)[0]
    assert run_test(program, test).status == "passed"
    assert run_test(program, test).status == "passed"


def test_real_and_lreal_equality_is_at_their_precision(tmp_path):
    src = tmp_path / "reals.st"
    src.write_text("""
{attribute 'test'}
FUNCTION_BLOCK TestReals
VAR r : REAL := 0.1; l : LREAL := 0.1; nan : REAL; END_VAR
ASSERT_EQUAL(0.1, r, 'REAL literal rounds to single precision like the variable');
ASSERT_EQUAL(0.1, l, 'LREAL');
ASSERT_NEAR(1.0, 1.0000001, 0.000001, 'near');
nan := SQRT(-1.0);
ASSERT_NEAR(0.0, nan, 1.0E30, 'NaN is never near');
END_FUNCTION_BLOCK
""")
    (outcome,) = run_files([str(src)])
    assert [f.message for f in outcome.failures] == ["NaN is never near"]


def test_assertions_are_type_checked(tmp_path):
    src = tmp_path / "bad.st"
    src.write_text("""
{attribute 'test'}
FUNCTION_BLOCK TestBad
ASSERT_EQUAL('a', 1, 'string against int');
ASSERT_TRUE(1, 'not a BOOL');
ASSERT_NEAR(1.0, 2.0, 'tolerance missing');
END_FUNCTION_BLOCK
""")
    result = load_program([str(src)])
    assert [(d.code, d.span.line) for d in result.errors] == [("E032", 4), ("E032", 5), ("E030", 6),
                                                                ("E032", 6)]


def test_bad_test_cycles_is_a_located_error(tmp_path):
    src = tmp_path / "cycles.st"
    src.write_text("{attribute 'test'}\n{attribute 'test_cycles' := 'many'}\n"
                   "FUNCTION_BLOCK TestX\nEND_FUNCTION_BLOCK\n")
    with pytest.raises(StTestError, match=r"cycles.st:3:1: .*test_cycles must be a positive"):
        run_files([str(src)])


def test_assertions_outside_a_test_run_are_harmless(tmp_path):
    src = tmp_path / "main.st"
    src.write_text("PROGRAM Main\nVAR n : INT; END_VAR\nn := n + 1;\n"
                   "ASSERT_TRUE(n < 0, 'always fails');\nEND_PROGRAM\n")
    program = load([str(src)])
    program.run(500)
    assert program.test_log.failed_count == 500
    assert len(program.test_log.failures) == program.test_log.LIMIT


def test_select_by_substring_and_glob():
    cases = [Case("st", "TestA", "x.st"), Case("st", "TestB", "y.st"),
             Case("scenario", "startup", "s/startup.toml")]
    assert [c.name for c in select(cases, "testa")] == ["TestA"]
    assert [c.name for c in select(cases, "y.st")] == ["TestB"]
    assert [c.name for c in select(cases, "Test*")] == ["TestA", "TestB"]
    assert select(cases, None) == cases


def test_summary_line_contract():
    case = Case("st", "T", "t.st")
    results = [CaseResult(case, "passed"), CaseResult(case, "failed"), CaseResult(case, "passed")]
    assert summary_line(results) == "2 passed, 1 failed"
    assert summary_line(results + [CaseResult(case, "skipped")]) == "2 passed, 1 failed, 1 skipped"


def test_collect_groups_loose_st_files_into_one_program():
    cases = collect([COUNTER, PASSING])
    assert [c.name for c in cases] == ["TestScaleFullRange", "TestCounterSaturates",
                                       "TestTimerInVirtualTime", "TestSkipped"]
    assert all(c.sources == (COUNTER, PASSING) for c in cases)


def test_cli_passing_run_prints_lines_and_summary():
    done = stplc("test", COUNTER, PASSING)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[-1] == "3 passed, 0 failed, 1 skipped"
    assert lines[0].startswith("PASS  ") and "TestScaleFullRange" in lines[0]
    assert any(line.startswith("SKIP  ") and "needs the brake hardware" in line for line in lines)


def test_cli_failing_run_exits_1_and_writes_junit(tmp_path):
    junit = tmp_path / "report" / "junit.xml"
    done = stplc("test", COUNTER, PASSING, FAILING, "--junit", str(junit))
    assert done.returncode == 1
    assert done.stdout.splitlines()[-1] == "3 passed, 3 failed, 1 skipped"
    assert "failing.st:13:1: ASSERT_EQUAL failed: expected 4, actual 3 (int fails)" in done.stdout
    root = ET.parse(junit).getroot()
    assert root.tag == "testsuites"
    assert (root.get("tests"), root.get("failures"), root.get("skipped")) == ("7", "3", "1")
    cases = {tc.get("name"): tc for tc in root.iter("testcase")}
    assert set(cases) == {"TestScaleFullRange", "TestCounterSaturates", "TestTimerInVirtualTime",
                          "TestSkipped", "TestEveryAssertionFails", "TestFailsOnThirdScan",
                          "TestFaults"}
    failure = cases["TestFaults"].find("failure")
    assert failure is not None and "out of range" in failure.get("message")
    assert cases["TestSkipped"].find("skipped") is not None
    assert cases["TestScaleFullRange"].find("failure") is None
    for suite in root.iter("testsuite"):
        assert int(suite.get("tests")) == len(suite.findall("testcase"))


def test_cli_k_selects_and_collect_only():
    done = stplc("test", COUNTER, FAILING, "-k", "third")
    assert done.returncode == 1
    assert done.stdout.splitlines()[-1] == "0 passed, 1 failed"
    listed = stplc("test", COUNTER, PASSING, "--collect-only")
    assert listed.returncode == 0
    assert listed.stdout.splitlines()[-1] == "4 tests collected"


def test_cli_bad_inputs_are_located_errors(tmp_path):
    missing = stplc("test", str(tmp_path / "nope.st"))
    assert missing.returncode == 1 and "no such file" in missing.stderr
    broken = tmp_path / "broken.st"
    broken.write_text("{attribute 'test'}\nFUNCTION_BLOCK TestX\nx := ;\nEND_FUNCTION_BLOCK\n")
    bad = stplc("test", str(broken))
    assert bad.returncode == 1 and "broken.st:3:" in bad.stderr
    assert "Traceback" not in bad.stderr + missing.stderr


def test_cli_parallel_run_reports_like_a_sequential_one():
    def strip_times(text):
        import re
        return re.sub(r"\(\d+\.\d+ s", "(", text)
    one = stplc("test", COUNTER, PASSING, FAILING)
    two = stplc("test", COUNTER, PASSING, FAILING, "-j", "2")
    assert two.returncode == one.returncode == 1
    assert strip_times(two.stdout) == strip_times(one.stdout)


def test_control_characters_are_written_as_st_escapes():
    assert escape_controls("bell \x07 tab\t nl\n $ del\x7f csi\x9b \ufffe") == \
        "bell $07 tab$T nl$N $ del$7F csi$9B $FFFE"
    assert string_literal("it's $1\x01") == "'it$'s $$1$01'"


def test_control_characters_reach_console_and_junit_as_st_escapes(tmp_path):
    src = tmp_path / "bell.st"
    src.write_text("{attribute 'test'}\nPROGRAM TestBell\n"
                   "ASSERT_TRUE(FALSE, 'bell $07 here');\n"
                   "ASSERT_EQUAL('abc', 'abc$01def', 'tab$Tthere');\nEND_PROGRAM\n")
    junit = tmp_path / "j.xml"
    done = stplc("test", str(src), "--junit", str(junit))
    assert done.returncode == 1
    assert "actual FALSE (bell $07 here)" in done.stdout
    assert "expected 'abc', actual 'abc$01def' (tab$Tthere)" in done.stdout
    assert not any(ch in done.stdout for ch in "\x07\x01\t")
    failure = ET.parse(junit).getroot().find(".//failure")
    assert failure.get("message").endswith("(bell $07 here)")
    assert "'abc$01def'" in failure.text


def test_a_function_marked_as_a_test_is_a_located_error(tmp_path):
    src = tmp_path / "fn.st"
    src.write_text("{attribute 'test'}\nFUNCTION TestF : BOOL\nTestF := TRUE;\nEND_FUNCTION\n")
    with pytest.raises(StTestError, match=r"fn.st:2:1: test TestF: .*PROGRAM or FUNCTION_BLOCK"
                       r".*not a FUNCTION"):
        run_files([str(src)])
    done = stplc("test", str(src))
    assert done.returncode == 1 and "not a FUNCTION" in done.stderr
    assert "Traceback" not in done.stderr


def test_a_path_named_twice_gives_its_tests_once():
    again = str(UNIT / "." / "test_counter.st")
    cases = collect([COUNTER, PASSING, again, PASSING])
    assert [c.name for c in cases] == ["TestScaleFullRange", "TestCounterSaturates",
                                       "TestTimerInVirtualTime", "TestSkipped"]
    whole = collect([str(UNIT), PASSING])        # a file also under a named directory
    assert len(whole) == len({(c.path, c.name) for c in whole}) == 7
    done = stplc("test", COUNTER, PASSING, PASSING)
    assert done.returncode == 0 and done.stdout.splitlines()[-1] == "3 passed, 0 failed, 1 skipped"


def test_cli_refuses_zero_jobs():
    done = stplc("test", COUNTER, PASSING, "-j", "0")
    assert done.returncode == 2 and "at least 1" in done.stderr
    assert "Traceback" not in done.stderr and "passed" not in done.stdout


def test_cli_nothing_to_run_exits_5_with_a_message(tmp_path):
    done = stplc("test", COUNTER, PASSING, "-k", "nomatch")
    assert done.returncode == 5
    assert "no tests matched -k nomatch (4 collected from" in done.stderr
    assert done.stdout.splitlines()[-1] == "0 passed, 0 failed"
    (tmp_path / "main.st").write_text("PROGRAM Main\nEND_PROGRAM\n")
    none = stplc("test", str(tmp_path / "main.st"))
    assert none.returncode == 5 and "no tests found in" in none.stderr


def test_trace_names_are_unique_before_anything_runs():
    files = ["a/scenarios/weird.toml", "b/scenarios/weird.toml", "a/scenarios/step.toml",
             "c/a/scenarios/Weird.toml", "d/weird.toml"]
    assert _trace_names(files) == ["a.weird.csv", "b.weird.csv", "step.csv", "a.Weird-2.csv",
                                   "d.weird.csv"]
    assert _trace_names(["x/scenarios/one.toml"]) == ["one.csv"]


FAILING_SCENARIO = """
[scenario]
name = "power-up\\u0001estop"
duration = "T#1s"
[[expect]]
kind = "eventually"
signal = "plant.v2"
low = 5.0
"""


def test_failing_traces_of_equally_named_scenarios_are_all_kept(tmp_path):
    for project in ("a", "b"):
        copy_winder_without_scenarios(tmp_path / project)
        (tmp_path / project / "scenarios" / "weird.toml").write_text(FAILING_SCENARIO)
    artifacts = tmp_path / "artifacts"
    junit = tmp_path / "j.xml"
    done = stplc("test", str(tmp_path / "a"), str(tmp_path / "b"), "-j", "2",
                 "--artifacts", str(artifacts), "--junit", str(junit))
    assert done.returncode == 1, done.stderr
    assert done.stdout.splitlines()[-1] == "0 passed, 2 failed"
    assert "power-up$01estop" in done.stdout and "\x01" not in done.stdout
    assert sorted(p.name for p in artifacts.iterdir()) == ["a.weird.csv", "b.weird.csv"]
    for project in ("a", "b"):
        assert f"trace saved to {artifacts / (project + '.weird.csv')}" in done.stdout
    names = [tc.get("name") for tc in ET.parse(junit).getroot().iter("testcase")]
    assert names == ["power-up$01estop", "power-up$01estop"]


SLOW_TESTS = """
{attribute 'test'}
PROGRAM TestFast
ASSERT_TRUE(TRUE, 'fast');
END_PROGRAM
""" + "".join(f"""
{{attribute 'test'}}
{{attribute 'test_cycles' := '100000000'}}
PROGRAM TestSlow{n}
VAR i : DINT; END_VAR
i := i + 1;
END_PROGRAM
""" for n in (1, 2, 3))


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_ctrl_c_reports_what_finished_and_writes_junit(tmp_path, jobs):
    src = tmp_path / "slow.st"
    src.write_text(SLOW_TESTS)
    junit = tmp_path / "j.xml"
    child = subprocess.Popen([sys.executable, "-m", "st_runtime", "test", "-j", jobs,
                              "--junit", str(junit), str(src)], cwd=ROOT, text=True,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             start_new_session=True)
    try:
        first = child.stdout.readline()
        assert first.startswith("PASS  ") and "TestFast" in first
        os.killpg(child.pid, signal.SIGINT)        # what a terminal's Ctrl-C does
        out, err = child.communicate(timeout=30)
    finally:
        if child.poll() is None:
            os.killpg(child.pid, signal.SIGKILL)
    assert child.returncode == 130
    assert out.splitlines()[-1] == "1 passed, 0 failed, 3 not run (interrupted)"
    assert "interrupted" in err and "Traceback" not in err
    root = ET.parse(junit).getroot()
    assert [tc.get("name") for tc in root.iter("testcase")] == ["TestFast"]


def test_stplc_test_takes_a_folder_of_twincat_object_files(tmp_path):
    """`stplc test` on a TwinCAT folder: its .TcPOU sources are loaded like `stplc run`
    loads them, and the unit tests among them run."""
    (tmp_path / "POUs").mkdir()
    (tmp_path / "POUs" / "TestAdd.TcPOU").write_text("""<?xml version="1.0" encoding="utf-8"?>
<TcPlcObject Version="1.1.0.1">
  <POU Name="TestAdd" Id="{00000000-0000-4000-8000-000000000001}" SpecialFunc="None">
    <Declaration><![CDATA[{attribute 'test'}
FUNCTION_BLOCK TestAdd
VAR
    n : INT := 2;
END_VAR
]]></Declaration>
    <Implementation>
      <ST><![CDATA[ASSERT_EQUAL(4, n + n, 'two and two');
ASSERT_EQUAL(5, n + n, 'two and two is not five');]]></ST>
    </Implementation>
  </POU>
</TcPlcObject>
""", encoding="utf-8")
    done = stplc("test", str(tmp_path))
    assert "0 passed, 1 failed" in done.stdout, done.stdout + done.stderr
    assert "two and two is not five" in done.stdout + done.stderr
    assert done.returncode == 1


def test_a_test_drives_a_program_of_the_code_under_test_at_its_own_period():
    """tests/st_program: a test calls a PROGRAM and reads its variables; a test's
    `test_period` sets its scan period (the 2 s guard ends on the 21st 100 ms scan, where
    10 ms scans would still be pumping)."""
    outcomes = by_name(run_files([str(ROOT / "tests" / "st_program" / "test_program_under_test.st")]))
    assert {name: o.status for name, o in outcomes.items()} == \
        {"TestProgramScalesItsInput": "passed", "TestProgramGuardAtItsOwnPeriod": "passed"}
    assert outcomes["TestProgramGuardAtItsOwnPeriod"].cycles == 21


def test_a_test_period_that_is_no_duration_is_named(tmp_path):
    source = tmp_path / "t.st"
    source.write_text("{attribute 'test'}\n{attribute 'test_period' := 'soon'}\n"
                      "PROGRAM TestX ASSERT_TRUE(TRUE, 'x'); END_PROGRAM\n")
    with pytest.raises(StTestError, match="test TestX: test_period must be a duration "
                                          "longer than zero \\(T#100ms\\), not 'soon'"):
        run_files([str(source)])
