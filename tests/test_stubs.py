"""Library stubs (`[project] stubs` in stplc.toml, issue 21 item 3): a folder of
declarations of a library stplc does not have checks clean with the project that uses
it; its types, constants and global variables are real; calling one of its FUNCTIONs,
FBs, METHODs, PROPERTYs or ACTIONs is a located fault at the call.

The project tests/stub_project uses the made-up library Tc3_Demo through its stubs: a
structure type, a qualified global constant in an array bound, a FUNCTION and an FB
with an FB_init, a method and a property. Its program logs at scan 3
(`fbLogger.Log(...)` at main.st:12:25).
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from st_runtime.project import ProjectError, load_project
from st_runtime.runtime.faults import PlcFault
from st_runtime.runtime.program import load

ROOT = Path(__file__).resolve().parent.parent
PROJECT = ROOT / "tests" / "stub_project"
STUB_FAULT = ("FB_DemoLogger.Log is a stub of library Tc3_Demo: it has no implementation "
              "in stplc")


def _load_project(folder: Path, **kwargs):
    project = load_project(folder / "stplc.toml")
    return project, load(project.sources, defines=project.defines, stubs=project.stubs,
                         **kwargs)


def _project(tmp_path: Path, main: str, stub: str, library: str = "Tc3_Demo") -> Path:
    """A project in tmp_path: `main` in main.st, `stub` in stubs/<library>/lib.st."""
    (tmp_path / "stubs" / library).mkdir(parents=True)
    (tmp_path / "stubs" / library / "lib.st").write_text(stub)
    (tmp_path / "main.st").write_text(main)
    (tmp_path / "stplc.toml").write_text('[project]\nstubs = ["stubs/"]\n')
    return tmp_path


def _fault(folder: Path, scans: int) -> PlcFault:
    _, program = _load_project(folder)
    with pytest.raises(PlcFault) as caught:
        for _ in range(scans):
            program.scan()
    return caught.value


# ---------------------------------------------------------------- the project key


def test_the_stub_files_are_not_sources_and_name_their_library():
    project = load_project(PROJECT / "stplc.toml")
    assert sorted(Path(f).name for f in project.sources) == ["main.st"]
    assert {Path(f).name: lib for f, lib in project.stubs.items()} == {
        "FB_DemoLogger.st": "Tc3_Demo", "F_DemoChecksum.st": "Tc3_Demo",
        "GVL_Demo.st": "Tc3_Demo", "ST_DemoMessage.st": "Tc3_Demo"}


def test_a_file_directly_in_the_stub_folder_is_of_the_folders_library(tmp_path):
    (tmp_path / "Tc2_Other").mkdir()
    (tmp_path / "Tc2_Other" / "f.st").write_text("FUNCTION F_X : INT\nEND_FUNCTION\n")
    (tmp_path / "main.st").write_text("PROGRAM Main\nEND_PROGRAM\n")
    (tmp_path / "stplc.toml").write_text('[project]\nstubs = ["Tc2_Other"]\n')
    project = load_project(tmp_path / "stplc.toml")
    assert list(project.stubs.values()) == ["Tc2_Other"]


@pytest.mark.parametrize("value, message", [
    ('"stubs/"', "[project] stubs must be a list of folder names"),
    ('["nowhere/"]', "[project] stubs: no folder 'nowhere/' in"),
])
def test_mistakes_in_the_key_name_it(tmp_path, value, message):
    (tmp_path / "main.st").write_text("PROGRAM Main\nEND_PROGRAM\n")
    (tmp_path / "stplc.toml").write_text(f"[project]\nstubs = {value}\n")
    with pytest.raises(ProjectError, match=message.replace("[", r"\[").replace("]", r"\]")):
        load_project(tmp_path / "stplc.toml")


# ---------------------------------------------------------------- checking


def test_the_project_checks_clean(stplc_here):
    result = stplc_here("check", "tests/stub_project")
    assert result.returncode == 0, result.stdout
    assert result.stdout.strip() == "checked 5 files: 0 errors, 0 warnings"


def test_without_its_stubs_the_project_does_not_check(stplc_here):
    result = stplc_here("check", "tests/stub_project/main.st")
    assert result.returncode == 1
    assert "ST_DemoMessage" in result.stdout and "FB_DemoLogger" in result.stdout


def test_an_error_in_a_stub_file_is_reported_there(tmp_path, stplc_here):
    _project(tmp_path, "PROGRAM Main\nVAR x : INT; END_VAR\nx := F_A(1);\nEND_PROGRAM\n",
             "FUNCTION F_A : INT\nVAR_INPUT a : T_Missing; END_VAR\nEND_FUNCTION\n")
    result = stplc_here("check", str(tmp_path))
    assert result.returncode == 1
    assert "stubs/Tc3_Demo/lib.st:2:" in result.stdout and "T_Missing" in result.stdout


# ---------------------------------------------------------------- running


def test_types_and_constants_of_the_stubs_are_real_and_the_run_goes_until_the_call(stplc_here):
    result = stplc_here("run", "tests/stub_project", "--cycles", "2", "--dump-json")
    assert result.returncode == 0, result.stderr
    main = json.loads(result.stdout)["Main"]
    assert len(main["aMessages"]) == 8                   # GVL_Demo.nMaxMessages
    assert main["aMessages"][0] == {"nId": 2, "sText": ""}
    assert main["fbLogger"] == {"bEnable": False, "bBusy": False, "nLogged": 0}


def test_calling_a_stub_is_a_fault_at_the_call(stplc_here):
    result = stplc_here("run", "tests/stub_project", "--cycles", "5")
    assert result.returncode == 2
    first, context = result.stderr.strip().splitlines()
    assert first == f"tests/stub_project/main.st:12:25: fault: {STUB_FAULT}"
    # The third scan (Main calls the logger when nScan = 3), in the logger; plain scans
    # are 10 ms apart from t = 0.
    assert context == "  = at t = 0.020 s, scan 3, in Main.fbLogger"


def test_the_engine_faults_in_the_third_scan_with_the_outputs_not_produced():
    project, program = _load_project(PROJECT)
    program.scan()
    program.scan()
    with pytest.raises(PlcFault) as caught:
        program.scan()
    fault = caught.value
    assert fault.message == STUB_FAULT
    assert (Path(fault.span.file).name, fault.span.line, fault.span.column) == ("main.st", 12, 25)
    main = program.instance("Main")
    assert main.read("nScan") == 3 and main.read("bLogged") is False


STUB = """
FUNCTION F_Sum : INT
VAR_INPUT a : INT; b : INT; END_VAR
VAR_OUTPUT carry : BOOL; END_VAR
END_FUNCTION

FUNCTION_BLOCK FB_Axis
VAR_INPUT bExecute : BOOL; END_VAR
VAR_OUTPUT bDone : BOOL; END_VAR
PROPERTY Position : LREAL
GET
END_GET
SET
END_SET
END_PROPERTY
ACTION Reset:
END_ACTION
END_FUNCTION_BLOCK
"""


@pytest.mark.parametrize("statement, column, name", [
    ("    y := 1 + F_Sum(a := 1, b := 2);", 14, "F_Sum"),
    ("    F_Sum(a := 1, b := 2, carry => c);", 5, "F_Sum"),
    ("    axis(bExecute := TRUE);", 5, "FB_Axis"),
    ("    r := axis.Position;", 15, "FB_Axis.Position"),
    ("    axis.Position := 2.5;", 10, "FB_Axis.Position"),
    ("    axis.Reset();", 10, "FB_Axis.Reset"),
])
def test_every_kind_of_call_faults_at_its_call(tmp_path, statement, column, name):
    main = ("PROGRAM Main\nVAR\n    axis : FB_Axis;\n    y : INT;\n    c : BOOL;\n"
            "    r : LREAL;\n    n : INT;\nEND_VAR\nn := n + 1;\nIF n = 2 THEN\n"
            f"{statement}\nEND_IF\nEND_PROGRAM\n")
    fault = _fault(_project(tmp_path, main, STUB), 2)
    assert fault.message == f"{name} is a stub of library Tc3_Demo: it has no " \
                            "implementation in stplc"
    assert (Path(fault.span.file).name, fault.span.line, fault.span.column) == \
        ("main.st", 11, column)


def test_a_stub_not_enabled_is_not_called(tmp_path):
    main = ("PROGRAM Main\nVAR y : INT; ok : BOOL := TRUE; END_VAR\n"
            "y := F_Sum(EN := FALSE, a := 1, b := 2, ENO => ok);\nEND_PROGRAM\n")
    _, program = _load_project(_project(tmp_path, main, STUB))
    program.scan()
    assert program.instance("Main").read("ok") is False


def test_a_stub_called_inside_a_user_function_faults_at_that_call(tmp_path):
    main = ("FUNCTION F_User : INT\nF_User := 2 * F_Sum(a := 1, b := 2);\nEND_FUNCTION\n"
            "PROGRAM Main\nVAR y : INT; END_VAR\ny := F_User();\nEND_PROGRAM\n")
    fault = _fault(_project(tmp_path, main, STUB), 1)
    assert (Path(fault.span.file).name, fault.span.line, fault.span.column) == ("main.st", 2, 15)


def test_a_user_fb_extending_a_stub_runs_its_own_code(tmp_path):
    main = ("FUNCTION_BLOCK FB_MyAxis EXTENDS FB_Axis\nVAR_OUTPUT n : INT; END_VAR\n"
            "n := n + 1;\nEND_FUNCTION_BLOCK\n"
            "PROGRAM Main\nVAR axis : FB_MyAxis; END_VAR\naxis();\nEND_PROGRAM\n")
    _, program = _load_project(_project(tmp_path, main, STUB))
    program.scan()
    program.scan()
    assert program.instance("Main").read("axis.n") == 2


def test_stubs_run_under_stplc_test(tmp_path, stplc_here):
    main = ("{attribute 'test'}\nPROGRAM T_Uses_The_Types\nVAR axis : FB_Axis; END_VAR\n"
            "ASSERT_FALSE(axis.bDone, 'not done');\nEND_PROGRAM\n"
            "{attribute 'test'}\nPROGRAM T_Calls_A_Stub\nVAR y : INT; END_VAR\n"
            "y := F_Sum(a := 1, b := 2);\nEND_PROGRAM\n")
    result = stplc_here("test", str(_project(tmp_path, main, STUB)))
    assert result.returncode == 1
    assert "1 passed, 1 failed" in result.stdout
    assert "F_Sum is a stub of library Tc3_Demo" in result.stdout
