"""Issue 23's acceptance fuzz test: the repository's projects (the winder and its paper
method, the tank, the two-plant and the equations-plant test projects), their ST,
project, scenario and plant files mutated, run through `stplc run` and `stplc test` in
this process. Whatever a mutant holds, the answer is an exit status the docs name, no
traceback, no internal error, a located message for a non-zero exit, and no hang
(tests/project_fuzz.py).

Seeded: STPLC_FUZZ_SEED (default below) and STPLC_FUZZ_CASES cases (default 30, within
STPLC_FUZZ_BUDGET seconds, default 15 s for the default count and none for a count given:
the cases not started by then are left out and said so); STPLC_FUZZ_ONLY=3,17 runs those
cases alone. A failure prints, for each failing case, its seed and number, the command,
the mutations, the diff and the output."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest

from project_fuzz import (PROJECTS, Case, Outcome, case_plan, judge, make_case, report,
                          run_case, run_cli)
from project_mutations import (dump_toml, duration_ns, mutate_st, parse_toml,
                               shorten_scenario, st_tokens)

from conftest import ROOT

# Any seed: the failures the campaigns of 2026-12-22 found are fixed (each is a fixed
# case in test_hostile_inputs.py), and a seed that fails now is a new finding.
DEFAULT_SEED = "23"
DEFAULT_CASES = 30
DEFAULT_BUDGET_S = 15.0
MIN_CASES = 8          # a budget that leaves fewer than this is a failure, not a pass


def _cases() -> list[int]:
    only = os.environ.get("STPLC_FUZZ_ONLY")
    if only:
        return [int(n) for n in only.split(",") if n.strip()]
    return list(range(int(os.environ.get("STPLC_FUZZ_CASES", DEFAULT_CASES))))


def test_mutated_projects_answer_with_a_located_message(tmp_path):
    seed = os.environ.get("STPLC_FUZZ_SEED", DEFAULT_SEED)
    numbers = _cases()
    default_budget = DEFAULT_BUDGET_S if "STPLC_FUZZ_CASES" not in os.environ else "inf"
    budget = float(os.environ.get("STPLC_FUZZ_BUDGET", default_budget))
    started = time.monotonic()
    failures, ran, seen = [], 0, set()
    for number in numbers:
        if time.monotonic() - started > budget and ran >= MIN_CASES and \
                "STPLC_FUZZ_ONLY" not in os.environ:
            break
        result = run_case(seed, number, tmp_path)
        ran += 1
        seen.add((result.case.project, result.case.command))
        if result.problems:
            failures.append(report(result.case, result.outcome, result.problems))
    if ran < len(numbers):
        print(f"project fuzz: seed {seed}: {ran} of {len(numbers)} cases ran within the "
              f"budget of {budget:g} s")
    if failures:
        pytest.fail(f"{len(failures)} of {ran} cases failed:\n\n" + "\n\n".join(failures),
                    pytrace=False)
    assert ran >= min(MIN_CASES, len(numbers))
    if len(numbers) >= DEFAULT_CASES and ran >= DEFAULT_CASES:
        assert len({project for project, _ in seen}) >= 3 and \
            {command for _, command in seen} == {"run", "test"}, seen


@pytest.mark.parametrize("project", sorted(PROJECTS))
def test_an_unmutated_copy_runs_clean(tmp_path, project):
    """The copy, the shortened scenario and the TOML writer leave a project that runs
    and whose scenario passes, and `judge` finds nothing wrong with that: the fuzz's
    failures come from the mutations."""
    number = next(n for n in range(200) if case_plan("base", n)[1:] == (project, "test"))
    case = make_case("base", number, tmp_path, mutate=False)
    for name in ("stplc.toml", "scenarios/fuzz.toml"):
        path = case.project_dir / name
        path.write_text(dump_toml(parse_toml(path.read_text(encoding="utf-8"))),
                        encoding="utf-8")
    case.argv += ["-k", "fuzz.toml"]
    outcome = run_cli(case.argv, case.folder.parent)
    assert outcome.status == 0 and judge(case, outcome) == [], outcome.text[-2000:]
    assert "fuzz.toml::" in outcome.out and outcome.out.endswith("1 passed, 0 failed\n")
    run = run_cli(["run", str(case.project_dir), "--duration", "200ms", "--dump-json"],
                  case.folder.parent)
    assert run.status == 0 and run.out.startswith("{"), run.text[-2000:]


def _case(tmp_path: Path, command: str = "run") -> Case:
    folder = tmp_path / "case0" / "demo"
    folder.mkdir(parents=True)
    (folder / "main.st").write_text("PROGRAM Main\nVAR x : INT; END_VAR\nx := x + 1;\n"
                                    "END_PROGRAM\n")
    (folder / "stplc.toml").write_text('[project]\nname = "demo"\n')
    return Case("s", 0, "demo", folder, [command, str(folder)])


@pytest.mark.parametrize("status, err, expected", [
    # The forms docs/running.md, docs/projects.md and docs/testing.md give.
    (1, "demo/main.st:3:6: error[E020]: type mismatch\n", []),
    (2, "demo/main.st:3:1: fault: division by zero\n  = at t = 0.020 s, scan 3, in Main\n", []),
    (1, "demo/stplc.toml: error: [cpu] profile '[]' is not one of default\n", []),
    (1, "demo/stplc.toml:2:8: error: invalid TOML: Expected newline\n", []),
    (1, "stplc: error: something went wrong\n", ["exit status 1 without a located message"]),
    (1, "demo/stplc.toml: error: something went wrong\n",
     ["names no key or table: demo/stplc.toml: error: something went wrong",
      "exit status 1 without a located message"]),
    (1, "demo/other.st:3:1: error[E001]: unexpected 'x'\n",
     ["located in a file that does not exist: demo/other.st:3:1: error",
      "exit status 1 without a located message"]),
    (1, "demo/main.st:99:1: error[E001]: unexpected 'x'\n",
     ["line 99 is beyond the end of demo/main.st (5 lines): demo/main.st:99:1: error",
      "exit status 1 without a located message"]),
    (2, "<unknown>: fault: stack overflow\n",
     ["the output holds '<unknown>: fault'", "exit status 2 without a located message"]),
    (None, "Traceback (most recent call last):\nRecursionError: too deep\n",
     ["exit status None is not one of [0, 1, 2]", "the output holds 'Traceback'"]),
    (2, "demo/main.st:3:1: fault: internal error of the engine: ValueError: x\n",
     ["the output holds 'internal error'"]),
    (3, "demo/main.st:3:1: fault: division by zero\n", ["exit status 3 is not one of [0, 1, 2]"]),
])
def test_judge_holds_the_docs_message_forms(tmp_path, status, err, expected):
    case = _case(tmp_path)
    assert judge(case, Outcome(status, "", err, 0.1)) == expected


def test_judge_finds_a_location_in_stplc_itself_and_a_hang(tmp_path):
    case = _case(tmp_path)
    inside = ROOT / "st_runtime" / "cli.py"
    err = f"{inside}:10:1: fault: the plant Tank failed in the step from t = 0 s\n"
    assert judge(case, Outcome(2, "", err, 0.1))[0].startswith(
        "located in stplc's own Python code")
    assert judge(case, Outcome(130, "", "stplc: interrupted\n", 30.0, timed_out=True)) == \
        ["no answer within 30 s (a hang)"]
    test_case = _case(tmp_path / "t", "test")
    failed = "FAIL  demo/main.st::TestX  (0.1 s)\n      demo/main.st:3:1: ASSERT_TRUE failed\n"
    assert judge(test_case, Outcome(1, failed, "", 0.1)) == []
    assert judge(test_case, Outcome(2, failed, "", 0.1)) == \
        ["exit status 2 is not one of [0, 1, 5]"]


def test_a_run_past_its_deadline_is_interrupted_and_marked(tmp_path):
    def endless(argv):
        while True:
            time.sleep(0.01)

    started = time.monotonic()
    outcome = run_cli(["run"], tmp_path, deadline_s=0.3, entry=endless)
    assert outcome.timed_out and outcome.status == 130
    assert time.monotonic() - started < 5


def test_the_toml_writer_reads_back_as_every_repository_file():
    files = [path for pattern in ("programs/**/*.toml", "tests/multi_plant/**/*.toml",
                                  "tests/equations_plant/**/*.toml")
             for path in sorted(ROOT.glob(pattern))]
    assert len(files) > 20
    for path in files:
        data = parse_toml(path.read_text(encoding="utf-8"))
        assert same_toml(parse_toml(dump_toml(data)), data), path


def same_toml(a, b) -> bool:
    """Equal TOML data, where nan equals nan (a scenario may write nan on purpose)."""
    if isinstance(a, float) and isinstance(b, float) and a != a and b != b:
        return True
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(same_toml(a[k], b[k]) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(same_toml(x, y) for x, y in zip(a, b))
    return type(a) is type(b) and a == b


@pytest.mark.parametrize("text, ns", [
    ("T#1m30s", 90_000_000_000), ("T#99900ms", 99_900_000_000), ("500ms", 500_000_000),
    ("TIME#1d2h", 93_600_000_000_000), ("LTIME#1us5ns", 1_005), ("T#1.5s", 1_500_000_000),
    ("T#1_000ms", 1_000_000_000),
])
def test_durations_read_as_iec_writes_them(text, ns):
    assert duration_ns(text) == ns


def test_a_shortened_scenario_keeps_what_falls_in_the_run():
    scenario = {"scenario": {"duration": "T#100s", "sample": "T#5s"},
                "action": [{"at": "T#0s", "set": {"x": 1}}, {"at": "T#3s", "set": {"x": 2}}],
                "expect": [{"kind": "within", "signal": "s", "from": "T#1s", "to": "T#50s"},
                           {"kind": "within", "signal": "s", "from": "T#60s"},
                           {"kind": "settles", "signal": "s", "after": "T#0s",
                            "within": "T#40s"}]}
    short = shorten_scenario(scenario, 2_000_000_000)
    assert short["scenario"] == {"duration": "T#2000ms"}
    assert short["action"] == [{"at": "T#0s", "set": {"x": 1}}]
    assert short["expect"] == [{"kind": "within", "signal": "s", "from": "T#1s"},
                               {"kind": "settles", "signal": "s", "after": "T#0s",
                                "within": "T#1000ms"}]


def test_st_edits_change_the_text_and_say_where():
    import random

    text = (ROOT / "programs" / "tank" / "pid.st").read_text(encoding="utf-8")
    assert "".join(t.text for t in st_tokens("x := 16#FF + T#1s;")) == "x:=16#FF+T#1s;"
    rng = random.Random(5)
    for _ in range(50):
        new, what = mutate_st(text, rng)
        line, column = what.split(":")[:2]
        assert new != text and int(line) >= 1 and int(column) >= 1, what
