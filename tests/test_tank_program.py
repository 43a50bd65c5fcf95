"""The second shipped machine, programs/tank: it checks clean, every scenario and ST unit
test of it passes, its virtual-time runs are byte-identical, and its plant drains as
Torricelli's law says (an oracle computed here from the parameter file, not from the
equations plant)."""

from __future__ import annotations

import csv
import math
import tomllib

import pytest

from st_runtime.project import find_project, load_project
from st_runtime.scenario import load_scenario, run_scenario
from st_runtime.st_tests import run_files

from conftest import ROOT

TANK = ROOT / "programs" / "tank"
SCENARIOS = sorted((TANK / "scenarios").glob("*.toml"))


def test_the_tank_ships_its_scenarios_and_runs_a_shift_by_default():
    """A scenario for each behaviour of the brief; `stplc run programs/tank` runs the shift."""
    assert {p.stem for p in SCENARIOS} >= {
        "fill", "outlet_disturbance", "inflow_disturbance", "sensor_wire_break",
        "sensor_stuck", "pump_trip", "pump_fails_to_start", "dry_run_sump_low",
        "dry_run_no_flow", "overflow_high_high", "overflow_backup_switch",
        "bumpless_transfer", "operation"}
    project = load_project(find_project(str(TANK)))
    assert project.scenario == str(TANK / "scenarios" / "operation.toml")


def test_the_project_checks_clean(stplc_here):
    done = stplc_here("check", "programs/tank")
    assert done.returncode == 0, done.stderr
    assert "0 errors, 0 warnings" in done.stdout + done.stderr


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_each_scenario_passes(path, tmp_path):
    result = run_scenario(path, trace_dir=tmp_path)
    assert result.passed, "\n".join(map(str, result.failures))
    assert result.duration_s == pytest.approx(load_scenario(path).duration_ns / 1e9, abs=1.0)


def test_the_st_unit_tests_pass():
    """The PID, alarm and signal tests, loaded with the code they test."""
    sources = [TANK / name for name in ("types.st", "pid.st", "alarm.st", "signals.st")]
    outcomes = run_files([str(p) for p in sources + sorted((TANK / "tests").glob("*.st"))])
    failed = [(o.test.name, o.status, o.failures) for o in outcomes if o.status != "passed"]
    assert failed == []
    assert {o.test.name for o in outcomes} >= {
        "TestPidProportionalStep", "TestPidIntegralRampSlope", "TestPidAntiWindupHoldsIntegral",
        "TestPidAntiWindupLowLimit", "TestPidDerivativeOnMeasurement",
        "TestPidNoDerivativeKickOnSetpoint", "TestPidBumplessManualToAuto",
        "TestPidModesAndManualReset"}


def _torricelli_level(t: float, h0: float) -> float:
    """T-101's level t seconds after the pump stopped at h0 (m), from plant.toml's own
    numbers: A dh/dt = -k sqrt(h), k = valve C_d a_out sqrt(2 g), so
    sqrt(h) = sqrt(h0) - k t / (2 A)."""
    parameters = tomllib.loads((TANK / "plant.toml").read_text())["parameters"]
    value = {name: entry["value"] for name, entry in parameters.items()}
    k = value["valve"] * value["C_d"] * value["a_out"] * math.sqrt(2.0 * value["g"])
    return (math.sqrt(h0) - k * t / (2.0 * value["area"])) ** 2


def test_runs_are_deterministic_and_the_tank_drains_by_torricelli(stplc_here, tmp_path):
    """Without an operator the pump stays off: the trace of 60 s, noise and all, is the
    same byte for byte each run, and the level follows Torricelli's law from 0.30 m."""
    traces = []
    for name in ("first.csv", "second.csv"):
        path = tmp_path / name
        done = stplc_here("run", "programs/tank", "--duration", "60s", "--trace", str(path))
        assert done.returncode == 0, done.stderr
        traces.append(path.read_bytes())
    assert traces[0] == traces[1]
    rows = list(csv.DictReader((tmp_path / "first.csv").open()))
    assert len(rows) == 60  # 0 s to 59 s: the tasks due at 60 s do not run
    counts = {row["%IW0"] for row in rows}
    assert len(counts) > 30  # LT-101's noise: the seeds are what repeats
    for row in rows:
        t = float(row["time"])
        assert float(row["plant.h"]) == pytest.approx(_torricelli_level(t, 0.30), rel=1e-7)
        assert float(row["plant.run"]) == 0.0
