"""Hostile input (issue 23): literals Python cannot read, negative shift counts, and project,
scenario and parameter files of the wrong shape. Each ends in a located message and a
non-zero exit (or a defined result), never a traceback or a hang."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from st_runtime.cli import main
from st_runtime.compiler.facts import walk
from st_runtime.frontend import ast as A
from st_runtime.frontend.parser import parse_text

from conftest import ROOT

WINDER = ROOT / "programs" / "winder"


def run(capsys, *args: str) -> tuple[int, str]:
    status = main(list(args))
    captured = capsys.readouterr()
    text = captured.out + captured.err
    assert "Traceback" not in text
    return status, text


@pytest.mark.parametrize("literal, message", [
    ("9" * 4400, "has 4400 digits: beyond the range of every integer type"),
    ("INT#" + "9" * 4400, "has 4400 digits: beyond the range of every integer type"),
    ("16#" + "F" * 5000, "has 5000 digits: beyond the range of every integer type"),
    ("T#" + "9" * 4400 + "ms", "4400 digits is beyond the range of LTIME"),
    ("9" * 4400 + ".0", "is too large for LREAL"),
])
def test_a_literal_of_thousands_of_digits_is_e007(tmp_path, capsys, literal, message):
    source = tmp_path / "big.st"
    kind = "TIME" if literal.startswith("T#") else "LREAL" if "." in literal else "LINT"
    source.write_text(f"PROGRAM P VAR x : {kind}; END_VAR x := {literal}; END_PROGRAM\n")
    status, text = run(capsys, "check", str(source))
    assert status == 1 and f"{source}:1:" in text and "error[E007]" in text, text[:500]
    assert message in text and "..." in text.splitlines()[0]     # the literal cut short


def test_leading_zeros_do_not_count_as_digits(tmp_path, capsys):
    source = tmp_path / "zeros.st"
    source.write_text("PROGRAM P VAR x : INT; END_VAR x := " + "0" * 4400 + "7; END_PROGRAM\n")
    status, text = run(capsys, "run", str(source), "--dump-json")
    assert status == 0 and '"x": 7' in text


def edited(tmp_path, source: Path, file: str, old: str, new: str) -> Path:
    """A copy of the project `source` with `old` replaced by `new` in its `file`."""
    folder = tmp_path / source.name
    shutil.copytree(source, folder)
    target = folder / file
    text = target.read_text()
    assert old in text, old
    target.write_text(text.replace(old, new, 1))
    return folder


def project(tmp_path, old: str, new: str) -> Path:
    """A copy of the winder with `old` replaced by `new` in its stplc.toml."""
    return edited(tmp_path, WINDER, "stplc.toml", old, new)


@pytest.mark.parametrize("old, new, message", [
    ('profile = "paper-plc"', "profile = []", "[cpu] profile '[]' is not one of"),
    ('signal = "t1"', 'signal = ["t1"]', "[[analog_inputs]] #1: signal must be the name of "
     "a plant signal"),
    ("substeps = 1", "substeps = 1000000000000000000000000000000", "[plant] substeps must be "
     "a whole number from 1 to 10,000"),
    ('watchdog = "T#50ms"', 'watchdog = "T#0ms"', "[tasks.Control] watchdog must be longer "
     "than zero"),
    ("range = [0.0, 2000.0]", "range = [false, 2000.0]", "range must be a pair of numbers"),
    ("parameters = { brake_model", "parameters = { K_EP = 0.0, brake_model",
     "[plant] parameters: winder parameter K_EP = 0 leaves the winder no operating point"),
    ("parameters = { brake_model", "parameters = { K_TM = 0.0, brake_model",
     "winder parameter K_TM = 0 leaves the winder no operating point"),
    ("parameters = { brake_model", "parameters = { K_EP = inf, brake_model",
     "winder parameter K_EP must be a finite number, got inf"),
])
def test_a_project_file_of_the_wrong_shape_is_located(tmp_path, capsys, old, new, message):
    folder = project(tmp_path, old, new)
    status, text = run(capsys, "run", str(folder), "--duration", "100ms")
    assert status == 1 and f"{folder / 'stplc.toml'}: error: " in text and message in text, text


@pytest.mark.parametrize("head, message", [
    ('duration = "T#1s"\nsample = "T#5s"', "sample = 5s is longer than the duration (1s)"),
    ('duration = "T#99999999d"', "is longer than a scenario may run (604800s"),
    ('duration = "T#1s"\nplant_parameters = { K_EP = 0.0 }',
     "[scenario] plant_parameters: winder parameter K_EP = 0 leaves the winder no "
     "operating point"),
])
def test_a_scenario_of_the_wrong_shape_is_located(tmp_path, capsys, head, message):
    folder = project(tmp_path, "[project]", "[project]")
    scenario = folder / "scenarios" / "bad.toml"
    scenario.write_text(f'[scenario]\n{head}\n[[expect]]\nkind = "no_fault"\n')
    status, text = run(capsys, "test", str(scenario))
    assert status == 1 and f"{scenario}: error: " in text and message in text, text
    # The default scenario of `stplc run` is blamed the same way, not the project file.
    toml = folder / "stplc.toml"
    toml.write_text(toml.read_text().replace("scenarios/production_run.toml",
                                             "scenarios/bad.toml"))
    status, text = run(capsys, "run", str(folder))
    assert status == 1 and f"{scenario}: error: " in text and message in text, text


def test_an_expectation_kind_that_is_not_a_name_is_located(tmp_path, capsys):
    folder = project(tmp_path, "[project]", "[project]")
    scenario = folder / "scenarios" / "kind.toml"
    scenario.write_text('[scenario]\nduration = "T#1s"\n[[expect]]\nkind = ["within"]\n'
                        'signal = "plant.t1"\nlow = 0.0\nhigh = 1.0\n')
    status, text = run(capsys, "test", str(scenario))
    assert status == 1 and "[[expect]] #1: kind ['within'] is not one of within" in text


def test_plant_parameters_for_a_project_without_a_plant_are_located(tmp_path, capsys):
    folder = tmp_path / "noplant"
    (folder / "scenarios").mkdir(parents=True)
    (folder / "p.st").write_text(
        "PROGRAM P VAR n : INT; END_VAR n := n + 1; END_PROGRAM\n"
        "CONFIGURATION C RESOURCE R ON PLC TASK T (INTERVAL := T#10ms, PRIORITY := 1);\n"
        "PROGRAM I WITH T : P; END_RESOURCE END_CONFIGURATION\n")
    (folder / "stplc.toml").write_text('[project]\nname = "noplant"\n')
    scenario = folder / "scenarios" / "pp.toml"
    scenario.write_text('[scenario]\nduration = "T#1s"\nplant_parameters = { k = 1.0 }\n'
                        '[[expect]]\nkind = "no_fault"\n')
    status, text = run(capsys, "test", str(folder))
    assert status == 1 and "[scenario] plant_parameters: the project" in text \
        and "has no plant" in text


@pytest.mark.parametrize("option", ["--trace", "--stats-json"])
def test_an_empty_output_path_is_a_usage_error(capsys, option):
    with pytest.raises(SystemExit) as exit_:
        main(["run", "programs/winder", option, ""])
    assert exit_.value.code == 2
    assert f"argument {option}: an empty path names no file" in capsys.readouterr().err


@pytest.mark.parametrize("body, dump", [
    # 300 terms of 200 in INT: 60,000 wraps to 60,000 - 65,536 (each step wraps alike).
    ("x := " + " + ".join(["y"] * 300) + ";", '"x": -5536'),
    ("x := " + " + ".join(["1"] * 1000) + ";", '"x": 1000'),
    # 1,990 terms, just inside the 2,000 levels: 398,000 = 6·65,536 + 4,784.
    ("x := " + " + ".join(["y"] * 1990) + ";", '"x": 4784'),
    # 200 - 249·200 + 1,200 = -48,400: beyond INT, wrapped by +65,536.
    ("x := " + " - ".join(["y"] * 250) + " + y * 2 * 3;", '"x": 17136'),
])
def test_sums_of_thousands_of_terms_compile_and_wrap(tmp_path, capsys, body, dump):
    source = tmp_path / "sum.st"
    source.write_text(f"PROGRAM P VAR x : INT; y : INT := 200; END_VAR {body} END_PROGRAM\n")
    status, text = run(capsys, "run", str(source), "--dump-json")
    assert status == 0 and dump in text, text[:300]


def test_walking_a_deep_tree_needs_no_recursion_and_keeps_source_order():
    unit, _ = parse_text("PROGRAM P VAR x : INT; END_VAR x := " + " + ".join(
        f"x{i}" for i in range(5000)) + "; END_PROGRAM\n", "deep.st")
    names = [node.name for node in walk(unit.items[0].body) if isinstance(node, A.Name)]
    assert names == ["x"] + [f"x{i}" for i in range(5000)]      # under the default limit


@pytest.mark.parametrize("body, column", [
    ("x := " + "ABS(" * 500 + "x" + ")" * 500 + ";", 42),      # the statement
    ("b := " + "NOT " * 500 + "TRUE;", 42),
    ("IF x = 0 THEN " * 150 + "x := 1;" + " END_IF;" * 150, None),
    ("x := " + "ABS(" * 3000 + "x" + ")" * 3000 + ";", None),
])
def test_nesting_beyond_the_limits_is_a_located_e090(tmp_path, capsys, body, column):
    source = tmp_path / "deep.st"
    source.write_text(f"PROGRAM P VAR x : INT; b : BOOL; END_VAR {body} END_PROGRAM\n")
    status, text = run(capsys, "run", str(source))
    assert status == 1 and "nest" in text, text[:300]
    (located,) = [line for line in text.splitlines() if "error[E090]" in line]
    assert located.startswith(f"{source}:1:" + (f"{column}:" if column else ""))


@pytest.mark.parametrize("declaration, target, size", [
    ("a : ARRAY[0..2147483647] OF INT;", "x64", "4,294,967,296"),
    ("a : ARRAY[1..16#FFFFFFFFFFFFFFFF] OF BOOL;", "x64", "18,446,744,073,709,551,615"),
    ("a : ARRAY[0..99999999] OF LREAL;", "x86", "800,000,000"),       # fine on x64
])
def test_a_variable_larger_than_the_targets_memory_is_e018(tmp_path, capsys, declaration,
                                                           target, size):
    source = tmp_path / "big.st"
    source.write_text(f"PROGRAM P VAR {declaration} END_VAR a[1] := a[1]; END_PROGRAM\n")
    status, text = run(capsys, "check", "--target", target, str(source))
    assert status == 1 and f"{source}:1:19: error[E018]:" in text and size in text, text
    if target == "x86":
        assert run(capsys, "check", str(source))[0] == 0       # x64: 1 GiB per variable


def test_a_diagnostic_in_a_line_of_thousands_of_characters_shows_the_part_around_it(
        tmp_path, capsys):
    source = tmp_path / "long.st"
    source.write_text("PROGRAM P VAR x : INT; END_VAR x := 1" + " + 1" * 500 + " + zz"
                      + " + 1" * 500 + "; END_PROGRAM\n")
    status, text = run(capsys, "check", str(source))
    head, _, shown, caret, *_ = text.splitlines()
    assert status == 1 and "error[E010]: unknown identifier 'zz'" in head
    assert len(shown) < 200 and shown.startswith("1 | ...") and shown.endswith("...")
    column = caret.index("^")
    assert caret[column:].rstrip() == "^^" and shown[column:column + 2] == "zz"


# ------------------------------------------------ found by the project fuzz test (seeded)

TANK = ROOT / "tests" / "equations_plant"


@pytest.mark.parametrize("command, file, old, new, message", [
    # stplc test names the compiler's error, not the first diagnostic (a warning).
    ("test", "level.st", "    level : REAL;                (* m *)",
     "    level : REAL := TRUE; unused : INT;",
     "level.st:6:21: error[E020]: type mismatch"),
    ("test", "level.st", "PRIORITY := 0)", "PRIORITY := ABS(0))",
     "level.st:20:53: error: the PRIORITY of task Fast must be a constant"),
    ("run", "level.st", "INTERVAL := T#100ms", "INTERVAL := LTIME#1ns",
     "level.st:20:32: error[E050]: the INTERVAL of task 'Fast' is LTIME#1ns, shorter than "
     "the 50 µs"),
    ("test", "level.st", "INTERVAL := T#100ms", "INTERVAL := T#49us",
     "level.st:20:32: error[E050]: the INTERVAL of task 'Fast' is T#49us"),
    ("run", "level.st", "PRIORITY := 0)", "PRIORITY := -9223372036854775808)",
     "level.st:20:53: error[E050]: the PRIORITY of task 'Fast' is -9223372036854775808: a "
     "priority is 0 (the highest) to 31"),
    ("run", "level.st", "PRIORITY := 0)", "PRIORITY := 32)", "the PRIORITY of task 'Fast' is 32"),
    # Past the checker (a constant it does not fold), the task model refuses it.
    ("run", "level.st", "PRIORITY := 0)", "PRIORITY := ABS(-40))",
     "level.st:20:53: error: the PRIORITY of task Fast must be a constant"),
    ("run", "stplc.toml", 'sources = ["level.st"]', 'sources = ["' + "y" * 300 + '.st"]',
     "stplc.toml: error: [project] sources: no file 'yyy"),
    ("run", "stplc.toml", "q_out = k * sqrt(max(h, 0.0))", "q_out = k * sqrt(max(h, (0/0)))",
     "stplc.toml:20:26: fault: division by zero in q_out (0 / 0)"),
    ("test", "scenarios/overfill.toml", 'duration = "T#120s"', 'duration = ["T#120s"',
     "overfill.toml:8:1: error: invalid TOML: Unclosed array"),
    ("test", "scenarios/overfill.toml", "[[expect]]",
     '[[action]]\nat = "T#1s"\nchannel = { "%IW0" = { delay = "T#1000000000000000000000d" } }'
     "\n[[expect]]", 'channel %IW0: delay is at most 60s'),
])
def test_project_mistakes_the_fuzz_test_found_are_located(tmp_path, capsys, command, file,
                                                          old, new, message):
    folder = edited(tmp_path, TANK, file, old, new)
    status, text = run(capsys, command, str(folder), *(["--duration", "1s"]
                                                      if command == "run" else []))
    assert status == 1 and message in text, text[-600:]
    assert "never used" not in text          # a warning is not the reason


@pytest.mark.parametrize("old, new, message", [
    ('watchdog = "T#50ms"', 'watchdog = ["T#50ms"]',
     "stplc.toml: error: [tasks.Control] watchdog '['T#50ms']' is not a duration"),
    ('period = "T#10ms"', 'period = { value = "T#10ms" }',
     "stplc.toml: error: [trace] period '{'value': 'T#10ms'}' is not a duration"),
    ('"configuration.st", ', '',
     "error: [plant] task 'Interrupt': the program declares no CONFIGURATION"),
])
def test_winder_project_mistakes_the_fuzz_test_found_are_located(tmp_path, capsys, old, new,
                                                                 message):
    folder = edited(tmp_path, WINDER, "stplc.toml", old, new)
    status, text = run(capsys, "run", str(folder), "--duration", "100ms")
    assert status == 1 and message in text, text[-600:]


@pytest.mark.parametrize("command", ["run", "test"])
def test_a_plant_whose_outputs_fail_at_the_initial_state_is_a_located_fault(tmp_path, capsys,
                                                                          command):
    """The tank's flow transmitter spanned over 0 m³/h: its output divides by zero as
    soon as the machine asks the plant for its signals, before any scan."""
    folder = edited(tmp_path, ROOT / "programs" / "tank", "plant.toml",
                    'ft_span = { value = 30.0,', 'ft_span = { value = 0.0,')
    status, text = run(capsys, command, str(folder), *(["--duration", "1s"]
                                                      if command == "run" else []))
    lines = (folder / "plant.toml").read_text().splitlines()
    line = next(n for n, text in enumerate(lines, 1) if text.startswith("ft_mA ="))
    column = lines[line - 1].index("16 * flow_in / ft_span") + 1     # the division's operand
    assert status == 1, text[-500:]
    assert f"plant.toml:{line}:{column}: fault: division by zero in ft_mA (0 / 0)" in text


def test_a_plant_driven_to_nan_is_a_fault_at_its_table_not_an_ad_converter_error(tmp_path,
                                                                                capsys):
    """The brake's D/A range widened a million times: the E/P is driven far past what
    the model holds, the state diverges, and the input channels have no reading for it:
    the A/D none for NaN, the unwind's encoder none for an infinite position (which of
    them meets the diverged state first is the plant's business; the fault names it)."""
    folder = edited(tmp_path, WINDER, "stplc.toml", "range = [0.0, 10.0]",
                    "range = [0.0, 10000000.0]")
    plant_line = next(n for n, line in enumerate((folder / "stplc.toml").read_text()
                                                 .splitlines(), 1) if line == "[plant]")
    status, text = run(capsys, "test", str(folder / "scenarios" / "accelerate.toml"))
    assert status == 1, text[-600:]
    assert f"stplc.toml:{plant_line}:1: fault: the plant Winder gave %IW" in text \
        and "its state diverged" in text, text[-600:]


@pytest.mark.parametrize("init", ["7", "x"])
def test_a_reference_with_an_initial_value_is_e020_not_a_null_write_at_run_time(init):
    from conftest import diagnose

    found = [(d.code, d.span.line) for d in diagnose(
        f"PROGRAM P VAR x : INT; r : REFERENCE TO INT := {init}; END_VAR x := r; END_PROGRAM\n")
        if d.is_error]
    assert found == [("E020", 1)]


def test_constant_sums_of_thousands_of_terms_fold_without_recursion(tmp_path, capsys):
    """A task's PRIORITY folded from 1,000 terms (the runtime's folding is iterative), and
    4,000 literals folded in a declaration and a body (each node from its operands)."""
    priority = " + ".join(["1 - 1"] * 1000)
    terms = " + ".join(["5"] * 4000)
    source = tmp_path / "sums.st"
    source.write_text(f"PROGRAM Main VAR x : DINT := {terms}; y : DINT; END_VAR\n"
                      f"y := {terms};\nEND_PROGRAM\nCONFIGURATION C RESOURCE R ON PLC\n"
                      f"TASK T (INTERVAL := T#10ms, PRIORITY := ({priority}));\n"
                      "PROGRAM M WITH T : Main;\nEND_RESOURCE END_CONFIGURATION\n")
    status, text = run(capsys, "run", str(source), "--duration", "20ms", "--dump-json")
    assert status == 0, text[-400:]
    assert '"x": 20000' in text and '"y": 20000' in text
