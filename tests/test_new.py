"""`stplc new NAME`: the starter project checks, runs and passes as written, with its plant
as equations or as a Python class (the same model, the same trace), or around an FMU (the
tank FMU of tests/fmu, built here); mistakes exit 1."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from st_runtime.cli import main
from st_runtime.starter import StarterError, write_starter
from st_runtime.trace import read_csv

from conftest import fmu_builder


def test_the_starter_checks_runs_and_passes(tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["new", "demo"]) == 0
    assert main(["check", "demo"]) == 0
    assert main(["run", "demo", "--duration", "300s", "--trace", "eq.csv"]) == 0
    capsys.readouterr()
    assert main(["test", "demo"]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "2 passed, 0 failed"
    assert (tmp_path / "demo" / "README.md").read_text().startswith("# demo")


def test_the_python_plant_form_gives_the_same_trace(tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert main(["new", "eq"]) == 0 and main(["new", "py", "--plant", "python"]) == 0
    assert (tmp_path / "py" / "tank.py").is_file()
    for name in ("eq", "py"):
        assert main(["run", name, "--duration", "60s", "--trace", f"{name}.csv"]) == 0
    capsys.readouterr()
    assert (tmp_path / "eq.csv").read_bytes() == (tmp_path / "py.csv").read_bytes()
    assert main(["test", "py"]) == 0


def test_mistakes_exit_1_with_a_message(tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    os.mkdir("taken")
    assert main(["new", "taken"]) == 1
    assert "'taken' exists already" in capsys.readouterr().err
    assert main(["new", "no good"]) == 1
    assert "a project's name is" in capsys.readouterr().err


@pytest.fixture(scope="module")
def tank_fmus(tmp_path_factory) -> dict[str, Path]:
    """The tank FMU: FMI 2.0 with both kinds (the starter runs its co-simulation) and
    FMI 3.0 with model exchange only."""
    build = fmu_builder()
    if build.find_compiler() is None:
        pytest.skip("no C compiler (cc, gcc or $CC) to build the test FMU")
    folder = tmp_path_factory.mktemp("fmus")
    return {"cs": build.build_fmu(folder / "cs" / "tank.fmu", 2, build_folder=folder),
            "me": build.build_fmu(folder / "me" / "tank.fmu", 3, ("me",),
                                  build_folder=folder)}


@pytest.mark.parametrize("kind", ["cs", "me"])
def test_the_fmu_starter_checks_runs_and_passes(tank_fmus, kind, tmp_path, capsys,
                                                monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["new", "level", "--plant", "fmu", str(tank_fmus[kind])]) == 0
    folder = tmp_path / "level"
    assert (folder / "tank.fmu").read_bytes() == tank_fmus[kind].read_bytes()
    assert main(["check", "level"]) == 0
    assert main(["run", "level", "--duration", "60s", "--trace", "level.csv"]) == 0
    capsys.readouterr()
    assert main(["test", "level"]) == 0
    assert capsys.readouterr().out.splitlines()[-1] == "2 passed, 0 failed"
    header, rows = read_csv("level.csv")
    assert header == ["time", "plant.h", "plant.q_out", "plant.q_in", "plant.high",
                      "plant.pump"]
    # The pump held at its start value 0: the tank drains from 0.5 m through k·√h, so
    # √h falls linearly, √h(t) = √0.5 − k·t / (2·area), to (√0.5 − 0.3)² at 60 s.
    h, expected = rows[-1][1], (0.5 ** 0.5 - 0.01 * 59.99 / 2) ** 2
    assert h == pytest.approx(expected, rel=1e-6)
    text = (folder / "stplc.toml").read_text()
    assert 'model = "tank.fmu"' in text and 'range = [0.0, 2.0]' in text     # h's min/max
    assert "F_Scale(hRaw, 0.0, 2.0)" in (folder / "control.st").read_text()


def test_the_command_line_takes_one_path_after_fmu(tank_fmus, tmp_path, capsys,
                                                   monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["new", "a", "--plant", "fmu"]) == 1
    assert "--plant fmu needs the FMU's path" in capsys.readouterr().err
    assert main(["new", "b", "--plant", "fmu", "x.fmu", "y.fmu"]) == 1
    assert "--plant takes a form and, for fmu, one PATH" in capsys.readouterr().err
    assert main(["new", "c", "--plant", "python", str(tank_fmus["cs"])]) == 1
    assert "a PATH follows only --plant fmu" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())


def test_fmu_starter_mistakes_are_named(tank_fmus, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(StarterError, match="--plant fmu needs the FMU's path"):
        write_starter("a", "fmu")
    with pytest.raises(StarterError, match="a PATH follows only --plant fmu"):
        write_starter("b", "equations", str(tank_fmus["cs"]))
    with pytest.raises(StarterError, match="missing.fmu: no such file"):
        write_starter("c", "fmu", "missing.fmu")
    Path("notes.fmu").write_text("not an archive")
    with pytest.raises(StarterError, match="notes.fmu is not an FMU"):
        write_starter("d", "fmu", "notes.fmu")
    assert not any(Path(name).exists() for name in "abcd")
