"""Tests of the diagnostic code documentation behind `stplc explain`.

Every code is documented, and the documentation is kept honest: each checkable `wrong`
example must make the parser or checker report its code, and each `right` example must
be free of errors and of that code. Scanning the package source for code strings makes
sure a code cannot be added to the checker without documenting it here. The P codes of
plants written as equations (plant/equations*.py) are held to the same: their examples
are equations files, loaded as plants.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import plant
import st_runtime
from plant.equations import EquationError, load_equations
from st_runtime.cli import main
from st_runtime.diagnostic_codes import CODES, CodeDoc, explain
from st_runtime.diagnostics import Diagnostic
from st_runtime.frontend.parser import parse_file, parse_text
from st_runtime.semantics.checker import check

PACKAGE_DIR = Path(st_runtime.__file__).parent
PLANT_DIR = Path(plant.__file__).parent
CODE_IN_SOURCE = re.compile(r"""["']([EW]0\d\d)["']""")
EQUATION_CODE_IN_SOURCE = re.compile(r"""["'](P0\d\d)["']""")

# Codes whose `wrong` example is correct but not diagnosed because of a checker bug:
# code -> reason. Those cases run as strict xfails, so a fix shows up as XPASS.
KNOWN_CHECKER_BUGS: dict[str, str] = {}


def diagnose(text: str, path: str) -> list[Diagnostic]:
    """Parse `text` and, when it parses, check it: all diagnostics of both phases."""
    unit, diags = parse_text(text, path)
    if unit is None:
        return list(diags)
    _, more = check([unit])
    return list(diags) + list(more)


def describe(diags: list[Diagnostic]) -> str:
    return "; ".join(f"{d.code}@{d.span.line}:{d.span.column} {d.message}" for d in diags) \
        or "no diagnostics"


def checkable_cases() -> list:
    cases = []
    for code, doc in CODES.items():
        if not doc.checkable or doc.is_equations:
            continue
        marks = ()
        if code in KNOWN_CHECKER_BUGS:
            marks = (pytest.mark.xfail(reason=KNOWN_CHECKER_BUGS[code], strict=True),)
        cases.append(pytest.param(doc, id=code, marks=marks))
    return cases


def source_codes() -> dict[str, list[str]]:
    """Every code string in the package's Python source, with the files it occurs in."""
    found: dict[str, list[str]] = {}
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        if path.name == "diagnostic_codes.py":
            continue
        for code in CODE_IN_SOURCE.findall(path.read_text(encoding="utf-8")):
            found.setdefault(code, []).append(str(path.relative_to(PACKAGE_DIR)))
    return found


# ---------------------------------------------------------------- the table itself


@pytest.mark.parametrize("code", sorted(CODES))
def test_every_code_is_documented(code: str) -> None:
    doc = CODES[code]
    assert isinstance(doc, CodeDoc)
    assert doc.code == code
    assert re.fullmatch(r"[EWP]0\d\d", code)
    assert doc.title.strip()
    assert doc.explanation.strip()
    assert doc.wrong.strip()
    assert doc.right.strip()
    assert doc.wrong != doc.right


def test_only_file_level_codes_are_unchecked() -> None:
    # E090 and E091 come from compiling and loading the program, not from checking it.
    assert {c for c, d in CODES.items() if not d.checkable} == {"E004", "E005", "E009", "E090",
                                                                     "E091", "W030"}


@pytest.mark.parametrize("doc", [pytest.param(d, id=c) for c, d in CODES.items() if d.checkable])
def test_examples_are_small_files(doc: CodeDoc) -> None:
    for example in (doc.wrong, doc.right):
        assert 4 <= len(example.splitlines()) <= 15, example


def test_codes_dataclass_is_frozen() -> None:
    with pytest.raises(AttributeError):
        CODES["E020"].title = "changed"  # type: ignore[misc]


# ---------------------------------------------------------------- the examples


@pytest.mark.parametrize("doc", checkable_cases())
def test_wrong_example_reports_its_code(doc: CodeDoc) -> None:
    diags = diagnose(doc.wrong, f"{doc.code}_wrong.st")
    hits = [d for d in diags if d.code == doc.code]
    assert hits, f"{doc.code} not reported for the wrong example: {describe(diags)}"
    if doc.is_warning:
        assert all(not d.is_error for d in hits), describe(hits)
    else:
        assert all(d.is_error for d in hits), describe(hits)


@pytest.mark.parametrize("doc", [pytest.param(d, id=c) for c, d in CODES.items()
                                 if d.checkable and not d.is_equations])
def test_right_example_is_accepted(doc: CodeDoc) -> None:
    diags = diagnose(doc.right, f"{doc.code}_right.st")
    errors = [d for d in diags if d.is_error]
    assert not errors, f"the right example of {doc.code} has errors: {describe(errors)}"
    same = [d for d in diags if d.code == doc.code]
    assert not same, f"the right example of {doc.code} still reports it: {describe(same)}"


EQUATION_DOCS = [pytest.param(d, id=c) for c, d in CODES.items() if d.is_equations]


def test_the_equation_language_codes_are_documented() -> None:
    assert [d.values[0].code for d in EQUATION_DOCS] == [f"P00{i}" for i in range(1, 10)]


@pytest.mark.parametrize("doc", EQUATION_DOCS)
def test_wrong_equations_example_reports_its_code(doc: CodeDoc) -> None:
    with pytest.raises(EquationError) as info:
        load_equations(doc.wrong, f"{doc.code}_wrong.toml")
    codes = [d.code for d in info.value.diagnostics]
    assert codes == [doc.code], str(info.value)
    assert all(d.is_error for d in info.value.diagnostics)


@pytest.mark.parametrize("doc", EQUATION_DOCS)
def test_right_equations_example_is_a_plant(doc: CodeDoc) -> None:
    model = load_equations(doc.right, f"{doc.code}_right.toml")
    equations_plant = model()
    rates = equations_plant.derivatives(0.0, equations_plant.initial_state(),
                                        dict(model.default_inputs))
    assert len(rates) == len(model.states)


def test_stplc_explain_p003(capsys) -> None:
    assert main(["explain", "P003"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("P003: state without its equation\n\n")
    assert "der(x) = ..." in out and "\nWrong:\n" in out and "\nRight:\n" in out
    assert "    der(T) = (20.0 - T) / 60.0" in out


def test_file_level_codes(tmp_path: Path) -> None:
    # E004 and E005 have command-line examples; exercise them through real files instead.
    _, unit, diags = parse_file(str(tmp_path / "missing.st"))
    assert unit is None and [d.code for d in diags] == ["E004"]
    _, unit, diags = parse_file(str(tmp_path))
    assert unit is None and [d.code for d in diags] == ["E004"]
    binary = tmp_path / "project.project"
    binary.write_bytes(b"PK\x03\x04\x00\x00binary project archive")
    _, unit, diags = parse_file(str(binary))
    assert unit is None and [d.code for d in diags] == ["E005"]
    assert all(d.is_error for d in diags)


# ---------------------------------------------------------------- explain()


def test_explain_format() -> None:
    text = explain("e020")
    assert text is not None
    doc = CODES["E020"]
    assert text.startswith(f"E020: {doc.title}\n\n")
    assert doc.title in text
    assert "\nWrong:\n" in text and "\nRight:\n" in text
    assert text.index("Wrong:") < text.index("Right:")
    wrong_part = text[text.index("Wrong:\n") + len("Wrong:\n"):text.index("\n\nRight:")]
    right_part = text[text.index("Right:\n") + len("Right:\n"):]
    for part, example in ((wrong_part, doc.wrong), (right_part, doc.right)):
        lines = part.rstrip("\n").split("\n")
        assert all(line.startswith("    ") or not line for line in lines), part
        assert "\n".join(line[4:] for line in lines) == example.rstrip("\n")


def test_explain_wraps_the_explanation() -> None:
    for code in CODES:
        text = explain(code)
        assert text is not None
        paragraph = text.split("\n\n")[1]
        assert " ".join(paragraph.split()) == CODES[code].explanation
        assert max(len(line) for line in paragraph.splitlines()) <= 80


@pytest.mark.parametrize("code", ["E020", "e020", " w004 ", "E001"])
def test_explain_is_case_insensitive(code: str) -> None:
    text = explain(code)
    assert text is not None
    assert text.startswith(code.strip().upper() + ":")


@pytest.mark.parametrize("code", ["E999", "", "W1", "E20", "X020"])
def test_explain_unknown_code(code: str) -> None:
    assert explain(code) is None


# ---------------------------------------------------------------- coverage of the source


def test_every_code_in_the_source_is_documented() -> None:
    found = source_codes()
    assert "E020" in found and "E001" in found, "the source scan found nothing"
    missing = {code: files for code, files in found.items() if code not in CODES}
    assert not missing, f"codes used in st_runtime but not documented in CODES: {missing}"


def test_every_documented_code_is_used() -> None:
    stale = sorted(set(CODES) - set(source_codes()) - set(equation_source_codes()))
    assert not stale, f"codes documented in CODES but never reported: {stale}"


def equation_source_codes() -> set[str]:
    """Every P code string in the equation language's modules (plant/equations*.py)."""
    return {code for path in sorted(PLANT_DIR.glob("equations*.py"))
            for code in EQUATION_CODE_IN_SOURCE.findall(path.read_text(encoding="utf-8"))}


def test_every_equation_language_code_in_the_source_is_documented() -> None:
    found = equation_source_codes()
    assert {"P001", "P009"} <= found, "the source scan found nothing"
    undocumented = sorted(found - set(CODES))
    assert not undocumented, f"P codes reported but not documented: {undocumented}"
