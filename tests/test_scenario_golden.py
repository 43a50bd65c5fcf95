"""Golden-trace comparison (matches_trace, --update-golden), plant parameter changes,
and `stplc test` on scenarios: failing scenarios reported with their values, JUnit, and
bad scenarios stopped before anything runs."""

from __future__ import annotations

import csv
import math
import re
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from conftest import ROOT, channel_fault_scenario, copy_winder_without_scenarios
from plant.winder import load_params
from st_runtime.scenario import ScenarioError, prepare_scenario, read_golden, run_scenario

WINDER = ROOT / "programs" / "winder"

SHORT = """
[scenario]
name = "short start"
duration = "T#3s"
sample = "T#100ms"
[[action]]
at = "T#0s"
set = { "%IX8.0" = true, "%IX8.2" = true }
[[expect]]
kind = "matches_trace"
trace = "golden.csv"
signals = ["plant.V", "plant.p"]
tolerance = { "plant.V" = 0.001, "*" = 1.0 }
"""


def stplc(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", *args], cwd=ROOT,
                          capture_output=True, text=True, timeout=120)


@pytest.fixture
def short(tmp_path) -> Path:
    path = tmp_path / "short.toml"
    path.write_text(SHORT, encoding="utf-8")
    return path


def test_a_missing_golden_trace_is_reported_before_running(short):
    with pytest.raises(ScenarioError, match=r"short.toml: error: \[\[expect\]\] #1 "
                       r"\(matches_trace\): trace: the golden trace .*golden.csv does not exist"):
        prepare_scenario(short, project_dir=WINDER)


def test_update_golden_records_and_the_next_run_matches(short, tmp_path):
    recorded = run_scenario(short, project_dir=WINDER, update_golden=True)
    assert recorded.passed
    times, columns = read_golden(tmp_path / "golden.csv")
    assert list(columns) == ["plant.V", "plant.p"]
    # one sample per 100 ms, stamped with the latest plant step (10 ms period) in it
    assert len(times) == 30
    assert times[0] == pytest.approx(0.09) and times[-1] == pytest.approx(2.99)
    again = run_scenario(short, project_dir=WINDER)
    assert again.passed, [str(f) for f in again.failures]


def test_a_deviation_names_signal_time_run_and_golden_values(short, tmp_path):
    run_scenario(short, project_dir=WINDER, update_golden=True)
    golden = tmp_path / "golden.csv"
    rows = list(csv.reader(golden.open()))
    rows[11][1] = repr(float(rows[11][1]) + 0.5)     # plant.V at the 11th sample, +0.5 V
    rows[21][2] = repr(float(rows[21][2]) - 50.0)    # plant.p at the 21st, -50 Pa
    with golden.open("w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(rows)
    result = run_scenario(short, project_dir=WINDER, trace_dir=tmp_path / "out")
    assert not result.passed
    (failure,) = result.failures
    t_v = float(rows[11][0])
    assert failure.time_s == t_v
    text = str(failure)
    assert text.startswith(f"matches_trace golden.csv from 0s to 3s: at t = {t_v:.2f} s "
                           "plant.V was ")
    assert "(tolerance 0.001); 2 samples off, the worst plant.p by 50" in text
    assert result.trace_path is not None and result.trace_path.exists()


def test_golden_trace_mistakes_are_located(short, tmp_path):
    (tmp_path / "golden.csv").write_text("time,plant.V\n0.0,1.0\n", encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"signals: 'plant.p' is not in the golden trace"):
        prepare_scenario(short, project_dir=WINDER)
    (tmp_path / "golden.csv").write_text("t,plant.V\n", encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"golden.csv:1: a trace starts with a 'time' column"):
        prepare_scenario(short, project_dir=WINDER)
    short.write_text(SHORT.replace('"*" = 1.0', '"plant.x" = 1.0'), encoding="utf-8")
    with pytest.raises(ScenarioError, match=r"tolerance plant.x: not one of the signals"):
        prepare_scenario(short, project_dir=WINDER)


def test_a_plant_parameter_change_takes_effect_at_its_time(tmp_path):
    path = tmp_path / "weak_ep.toml"
    path.write_text("""
[scenario]
duration = "T#8s"
[[action]]
at = "T#0s"
set = { "%IX8.0" = true }
[[action]]                 # the E/P valve loses its supply: no pressure for any voltage
at = "T#2s"
parameters = { K_EP = 0.0 }
[[expect]]                 # the standstill hold: the brake ramps to 2 V, p towards K_EP * 2 V
kind = "never"
signal = "plant.p"
low = 0.0
[[expect]]                 # ... and, without supply, decays with tau_EP from 2 s
kind = "eventually"
signal = "plant.p"
high = HELD
from = "T#2s"
""".replace("HELD", repr(0.1 * load_params().K_EP * 2.0)), encoding="utf-8")
    # With the supply, p stays above a tenth of its hold from 2 s on: V ramps at 1 V/s from
    # 0 V, and through the E/P's lag p(2 s) = K_EP·(2 − τ·(1 − e^(−2/τ))) = 0.54·K_EP at
    # τ = 3 s, rising towards 2·K_EP. Without it, p(2 s)·e^(−(t − 2 s)/τ) falls below
    # 0.2·K_EP about 3 s later.
    result = run_scenario(path, project_dir=WINDER)
    assert result.passed, [str(f) for f in result.failures]
    unchanged = path.read_text().replace("parameters = { K_EP = 0.0 }", "plant = { n = 0.0 }")
    path.write_text(unchanged, encoding="utf-8")
    (failure,) = run_scenario(path, project_dir=WINDER).failures
    assert failure.expectation.startswith("eventually plant.p")
    path.write_text(unchanged.replace("plant = { n = 0.0 }", "parameters = { K_EP = 0.0 }"))
    path.write_text(path.read_text().replace("K_EP = 0.0", "K_XX = 0.0"))
    with pytest.raises(ScenarioError, match=r"\[\[action\]\] #2: parameters: the plant has no "
                       r"tunable parameter 'K_XX' \(tunable: tau_EP, K_EP"):
        prepare_scenario(path, project_dir=WINDER)


@pytest.fixture
def project_copy(tmp_path) -> Path:
    return copy_winder_without_scenarios(tmp_path / "winder")


# Without actions the line stays in its power-up E-stop at standstill, where the brake
# ramps from 0 V to its 2 V hold at 1 V/s (hmi.st), 0.05 V a 50 ms scan: at 1 s the plant
# has the 20 scans' 1 V (3277 counts of the D/A's 0..32767 for 0..10 V).
VIOLATED = """
[scenario]
name = "violated on purpose"
duration = "T#2s"
[[expect]]
kind = "within"
signal = "plant.V"
low = 0.0
high = 0.5
from = "T#1s"
[[expect]]
kind = "eventually"
signal = "plant.v2"
low = 20.0
"""
VOLTS_AT_1S = round(1.0 / 10.0 * 32767) * 10.0 / 32767


def test_cli_reports_failing_scenarios_and_writes_junit(project_copy, tmp_path, stplc_here):
    (project_copy / "scenarios" / "violated.toml").write_text(VIOLATED, encoding="utf-8")
    junit = tmp_path / "junit.xml"
    done = stplc_here("test", str(project_copy), "--junit", str(junit),
                 "--artifacts", str(tmp_path / "artifacts"))
    assert done.returncode == 1, done.stderr
    lines = done.stdout.splitlines()
    assert lines[-1] == "0 passed, 1 failed"
    assert lines[0].startswith("FAIL  ") and "violated.toml::violated on purpose" in lines[0]
    assert "trace saved to" in lines[0] and (tmp_path / "artifacts" / "violated.csv").exists()
    assert any(f"within plant.V [0, 0.5] from 1s to 2s: at t = 1.00 s the value was "
               f"{VOLTS_AT_1S:g}" in line for line in lines)
    case = ET.parse(junit).getroot().find("testsuite/testcase")
    assert case.get("name") == "violated on purpose"
    assert case.find("failure").text.count("\n") == 1          # both expectations listed


def test_cli_stops_on_a_bad_scenario_before_running_any(project_copy, stplc_here):
    scenarios = project_copy / "scenarios"
    (scenarios / "a_good.toml").write_text(VIOLATED, encoding="utf-8")
    (scenarios / "b_bad.toml").write_text(VIOLATED.replace("plant.v2", "Regulator.nope"),
                                          encoding="utf-8")
    done = stplc_here("test", str(project_copy))
    assert done.returncode == 1
    assert done.stdout == ""                                   # nothing ran
    assert "b_bad.toml: error: [[expect]] #2 (eventually): signal:" in done.stderr
    assert "Traceback" not in done.stderr


# At standstill, E-stop or not, the regulator ramps the brake from the power-up's 0 V to
# its 2 V hold at 1 V/s (hmi.st), 0.05 V a 50 ms scan: the program's output is 0.2 V by
# 200 ms (the scan at 150 ms), 1 V by 1 s, 2 V from 2 s.
FAULTS = """
[scenario]
duration = "T#3s"
[[action]]
at = "T#0s"
set = { "%IX8.0" = true }
[[action]]                 # a slow link to the E/P: 1 s
at = "T#200ms"
channel = { "%QW0" = { delay = "T#1s" } }
[[action]]                 # the D/A module dies: the E/P gets 0 V
at = "T#2s"
channel = { "%QW0" = { lost = "zero" } }
[[expect]]                 # the plant still sees the 0.2 V of the link's start a second later
kind = "within"
signal = "plant.V"
low = 0.15
high = 0.25
from = "T#200ms"
to = "T#1200ms"
[[expect]]                 # ... while the program's output already ramps on
kind = "eventually"
signal = "eng.%QW0"
low = 1.0
to = "T#1200ms"
[[expect]]
kind = "within"
signal = "plant.V"
equals = 0.0
from = "T#2010ms"
[[expect]]
kind = "never"
signal = "eng.%QW0"
high = 1.0
from = "T#2s"
"""


def test_channel_faults_delay_and_lost_output(tmp_path):
    path = tmp_path / "faults.toml"
    path.write_text(FAULTS, encoding="utf-8")
    result = run_scenario(path, project_dir=WINDER)
    failures = [str(f) for f in result.failures]
    # everything holds except the last: the program's output is not at 0 V, only the plant's
    assert len(failures) == 1 and failures[0].startswith("never eng.%QW0 <= 1"), failures
    path.write_text(FAULTS.replace('channel = { "%QW0" = { delay = "T#1s" } }',
                                   'channel = { "%QW0" = { delay = "T#0s" } }'))
    undelayed = [f.expectation for f in run_scenario(path, project_dir=WINDER).failures]
    assert undelayed[0].startswith("within plant.V [0.15, 0.25]")


def test_a_delayed_input_link_applied_during_the_run(tmp_path):
    """A delay put on an A/D channel's link while the machine runs (the channel is
    replaced by a wrapper then): from then on the sensor reads what the plant was half a
    second earlier. On the paper's motor-like brake, whose standstill hold pressure moves
    the resting roll and so the tension (the project's friction brake keeps it at 0 N)."""
    path = tmp_path / "slow_sensor.toml"
    path.write_text("""
[scenario]
duration = "T#3s"
record = ["eng.%IW0", "plant.t1"]
plant_parameters = { brake_model = "motor" }
[[action]]
at = "T#0s"
set = { "%IX8.0" = true, "%IX8.2" = true }
[[action]]
at = "T#1s"
channel = { "%IW0" = { delay = "T#500ms" } }
[[expect]]
kind = "no_fault"
""", encoding="utf-8")
    result = run_scenario(path, project_dir=WINDER)
    assert result.passed, [str(f) for f in result.failures]
    times, reading, tension = result.times, result.samples["eng.%IW0"], result.samples["plant.t1"]
    # The load cell's card filters its input (stplc.toml: `filter`, a first-order lag run
    # at every plant step, exact for a value held over the step, starting settled): what
    # the card converts is the plant's tension through that filter (docs/plant.md).
    channel = next(c for c in tomllib.loads((WINDER / "stplc.toml").read_text())
                   ["analog_inputs"] if c["address"] == "%IW0")
    alpha = -math.expm1(-0.01 / channel["filter"]) if channel.get("filter") else 1.0
    filtered, y = [], tension[0]
    for u in tension:
        y += alpha * (u - y)
        filtered.append(y)
    late = {round(t, 2): x for t, x in zip(times, reading)}
    then = {round(t, 2): x for t, x in zip(times, filtered)}
    step = 2000.0 / 32767                                           # one count of the A/D
    assert all(abs(late[t] - then[t]) <= step for t in then if t < 1.0)
    assert max(abs(then[t] - then[round(t - 0.5, 2)]) for t in then if t >= 1.6) > 10 * step
    assert all(abs(late[t] - then[round(t - 0.5, 2)]) <= step for t in then if t >= 1.6)


def test_a_noisy_sensor(tmp_path):
    path = tmp_path / "noise.toml"
    text = """
[scenario]
duration = "T#2s"
[[action]]
at = "T#1s"
channel = { "%IW0" = { noise_std = NOISE } }
[[expect]]
kind = "max_step"            # the tension moves by up to ~9 N per 10 ms here
signal = "eng.%IW0"
limit = 20.0
from = "T#800ms"
"""
    path.write_text(text.replace("NOISE", "0.0"), encoding="utf-8")
    assert run_scenario(path, project_dir=WINDER).passed
    path.write_text(text.replace("NOISE", "50.0"), encoding="utf-8")
    (failure,) = run_scenario(path, project_dir=WINDER).failures
    assert failure.time_s >= 1.0


@pytest.mark.parametrize("fault, message", [
    ('{ "%QW0" = { noise_std = 1.0 } }', "noise_std is for an analog input"),
    ('{ "%IW0" = { lost = "hold" } }', "lost is for an output channel"),
    ('{ "%IW0" = { delay = "T#5ms" } }', "not a whole number of plant steps"),
    ('{ "%IW9" = { delay = "T#10ms" } }', "no channel at %IW9"),
    ('{ "%IW0" = { jitter = 1 } }', "unknown key 'jitter'"),
    ('{ "%QW0" = { lost = "maybe" } }', 'lost is "hold"'),
])
def test_channel_fault_mistakes(tmp_path, fault, message):
    path = channel_fault_scenario(tmp_path / "bad.toml", fault)
    with pytest.raises(ScenarioError, match=r"\[\[action\]\] #1.*" + re.escape(message)):
        prepare_scenario(path, project_dir=WINDER)


def test_a_broken_web_carries_no_tension(tmp_path):
    path = tmp_path / "broken_web.toml"
    path.write_text("""
[scenario]
duration = "T#4s"
[[action]]
at = "T#0s"
set = { "%IX8.0" = true, "%IX8.2" = true }
[[action]]
at = "T#1s"
plant = { t1 = 0.0 }
parameters = { E = 1.0 }        # Pa: a web of no stiffness
[[expect]]
kind = "within"
signal = "plant.t1"
low = -0.001
high = 0.001
from = "T#1010ms"
[[expect]]                  # the regulator sees it on its tension input
kind = "eventually"
signal = "eng.%IW0"
high = 1.0
from = "T#1s"
""", encoding="utf-8")
    result = run_scenario(path, project_dir=WINDER)
    assert result.passed, [str(f) for f in result.failures]
    path.write_text(path.read_text().replace("E = 1.0 ", "E = 0.0 "))
    with pytest.raises(ScenarioError, match=r"\[\[action\]\] #2: parameters: winder parameter "
                       r"E must be positive"):
        prepare_scenario(path, project_dir=WINDER)


def test_stplc_run_of_the_winder_runs_its_default_scenario(tmp_path):
    trace = tmp_path / "run.csv"
    default = WINDER / "scenarios" / "production_run.toml"
    duration = prepare_scenario(default, project_dir=WINDER)[0].duration_ns // 1_000_000_000
    done = stplc("run", "programs/winder", "--trace", str(trace))
    assert done.returncode == 0, done.stderr
    lines = done.stderr.splitlines()
    assert lines[-1] == ("scenario 'production run: accelerate, steady state, normal stop' "
                         "(programs/winder/scenarios/production_run.toml): passed, "
                         f"{duration} s of virtual time")       # last, after the task statistics
    table = lines.index("task statistics (modelled times in µs)")
    assert [line.split()[0] for line in lines[table + 2:table + 5]] == \
        ["Interrupt", "Control", "MainTask"]
    assert lines[table + 5].startswith("last min max mean p99")      # the legend
    from st_runtime.trace import read_trace
    columns = read_trace(str(trace))
    assert columns["time"][-1] == pytest.approx(duration, abs=0.011)
    # The scenario's actions ran: run at 10 s, at top speed from about 116 s (its header),
    # stop at 170 s, at standstill from about 244 s.
    top_speed = [v for t, v in zip(columns["time"], columns["plant.v2"]) if 125 <= t <= 170]
    assert min(top_speed) > 24.9
    assert abs(columns["plant.v2"][-1]) < 0.1       # below the regulator's ZERO_SPEED


def test_a_failing_default_scenario_fails_the_run(project_copy, stplc_here):
    (project_copy / "scenarios" / "violated.toml").write_text(VIOLATED, encoding="utf-8")
    project_file = project_copy / "stplc.toml"
    project_file.write_text(project_file.read_text().replace(
        "[project]\n", '[project]\nscenario = "scenarios/violated.toml"\n'))
    done = stplc_here("run", str(project_copy))
    assert done.returncode == 1
    assert (f"within plant.V [0, 0.5] from 1s to 2s: at t = 1.00 s the value was "
            f"{VOLTS_AT_1S:g}") in done.stderr
    assert "scenario 'violated on purpose'" in done.stderr and "failed (2 expectations)" in done.stderr


# The golden trace of the start-up regression (programs/winder/scenarios/start_regression.toml)
# was recorded by the implementation (`stplc test ... --update-golden`): a change detector.
# What it holds is checked here against sources of its own: the scenario's actions (E-stop
# circuit closed at 0.5 s, run at 10 s), the regulator's settings (hmi.st: the standstill
# voltage 2 V reached at 1 V/s from the power-up's 0 V; the Control task's 50 ms), the
# D/A's resolution (stplc.toml: 0..10 V in 0..32767 counts), the line ramp's limit from
# the roll's inertia (roll.st's rule: the inertia gives at most 90 % of the setpoint, with
# the roll's geometry of plant/winder_params.toml) and the plant's equation (9).
START_GOLDEN = WINDER / "scenarios" / "golden" / "start_regression.csv"
STANDSTILL_VOLTAGE, HOLD_RAMP_V_PER_S = 2.0, 1.0
CONTROL_PERIOD_S, RUN_S, SETPOINT_N = 0.05, 10.0, 800.0
DA_COUNT_V = 10.0 / 32767


def roll_inertia(radius: float) -> float:
    """J = J_core + π/2·ρ·w·(R⁴ − R_core⁴) for the fine-paper roll of winder_params.toml
    (ρ 800 kg/m³, w 2.5 m, R_core 0.3 m, J_core 264 kg·m²)."""
    import math
    return 264.0 + math.pi / 2 * 800.0 * 2.5 * (radius ** 4 - 0.3 ** 4)


def test_the_start_up_golden_trace_is_what_the_machine_must_do():
    times, columns = read_golden(START_GOLDEN)
    tension, volts, speed, pressure = (columns[k] for k in ("plant.t1", "plant.V", "plant.v2",
                                                            "plant.p"))
    # 30 s sampled every 100 ms, each sample stamped with the plant step (10 ms) before it
    assert times == pytest.approx([0.09 + 0.1 * k for k in range(300)], abs=1e-9)
    prm = load_params()
    assert all(0.0 <= v <= 10.0 for v in volts)
    assert all(t1 >= 0.0 for t1 in tension) and all(v2 >= 0.0 for v2 in speed)
    # The line may accelerate at most so fast that the roll's inertia alone gives 90 % of
    # the setpoint: the full roll's (R 1.2 m) until the radius is measured, the
    # operating point's (R1 0.9 m) after.
    full_roll = 0.9 * SETPOINT_N * 1.2 ** 2 / roll_inertia(1.2)
    mid_roll = 0.9 * SETPOINT_N * prm.R1 ** 2 / roll_inertia(prm.R1)
    assert mid_roll == pytest.approx(0.2536, abs=1e-3) and full_roll == pytest.approx(0.1535, abs=1e-3)
    for t, t1, v, v2 in zip(times, tension, volts, speed):
        if t < RUN_S:
            # No run command: nothing moves and the web carries nothing; the brake ramps
            # from the power-up's 0 V to the standstill voltage, 50 ms a scan at 1 V/s.
            assert (t1, v2) == (0.0, 0.0), t
            scans = int(round(t * 1000)) // int(CONTROL_PERIOD_S * 1000) + 1
            ramp = HOLD_RAMP_V_PER_S * CONTROL_PERIOD_S * scans
            assert abs(v - min(STANDSTILL_VOLTAGE, ramp)) <= DA_COUNT_V, t
        else:
            # The windup follows the line ramp, never faster than the mid-roll limit.
            assert v2 <= mid_roll * (t - RUN_S), t
            if t >= 20.0:         # the tension built up: held near the setpoint
                assert 0.95 * SETPOINT_N <= t1 <= 1.4 * SETPOINT_N, t
    i25, i30 = times.index(next(t for t in times if t >= 25.0)), len(times) - 1
    mean_accel = (speed[i30] - speed[i25]) / (times[i30] - times[i25])
    assert 0.9 * full_roll <= mean_accel <= 1.02 * mid_roll, mean_accel
    # Equation (9) with the friction brake slipping: R1·t1 = J1·dω1/dt·R1 + B1·ω1 +
    # K_TB·p, i.e. t1 = (J1·a1 + B1·v1)/R1² + K_TB·p/R1, the unwind running slower than
    # the windup by the web's strain (v1 = v2·(1 − t1/EA), from (10) at steady state).
    for i in range(len(times)):
        if times[i] < 20.0 or i + 5 >= len(times):
            continue
        t1, v2 = tension[i], speed[i]
        strain = 1.0 - t1 / prm.EA
        a1 = (speed[i + 5] - speed[i - 5]) / (times[i + 5] - times[i - 5]) * strain
        expected = (prm.J1 * a1 + prm.B1 * v2 * strain) / prm.R1 ** 2 + prm.K_TB * pressure[i] / prm.R1
        assert abs(t1 - expected) <= 0.03 * expected, times[i]
