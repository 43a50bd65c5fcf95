"""Scenario files: a timeline of operator actions run against a project's machine, and
expectations checked on the recorded signals.

A scenario is a TOML file, usually under a project's `scenarios/` directory:

    [scenario]
    name = "accelerate to top speed"    # default: the file's stem
    duration = "T#100s"                 # virtual time to run (required)
    sample = "T#10ms"                   # sampling period of actions and expectations
                                        # (default: the plant task's period; a multiple of it)
    record = ["plant.v2"]               # extra signals for the CSV trace (optional)
    plant_parameters = { brake_model = "friction", R1 = 0.6, J1 = 750.0 }
                                        # this trial's plant: changes to the project's
                                        # parameter set, model options included (optional)

    [[action]]                          # the operator's / HMI's actions, in time order
    at = "T#0s"
    set = { "%IX8.0" = true, "%IX8.2" = true, "Regulator.tensionSetpoint" = 800.0 }

    [[action]]
    at = "T#60s"
    ramp = { target = "Regulator.tensionSetpoint", to = 600.0, over = "T#10s" }

    [[action]]
    at = "T#70s"
    force = { "%IW0" = 16384 }          # a stuck sensor: the input keeps this value
    [[action]]
    at = "T#75s"
    unforce = ["%IW0"]                  # the A/D drives it again
    [[action]]
    at = "T#80s"
    plant = { t1 = 0.0 }                # set plant states (a broken web: no tension)

    [[expect]]
    kind = "within"                     # low <= x <= high at every sample of the window
    signal = "plant.t1"
    low = 780.0
    high = 820.0
    from = "T#80s"                      # window: default from 0 to the end of the run
    to = "T#100s"

Times are IEC duration literals (`"T#1m30s"`); `"500ms"` without the prefix is accepted too.

Actions (one or more of these keys per `[[action]]`, applied in the order listed):
- `set`: variables `Instance.var` / `GLOBALS.var` (or a path into an FB instance or a
  struct, `Instance.fb.var`), as an HMI writes them. The value is
  converted to the variable's type: BOOL from true/false, integers from whole numbers
  (range checked), REAL/LREAL from numbers, enums by value name (`"Manual"`), TIME from a
  duration literal, STRING from a string. `%I` addresses are driven on the field side of
  the image with the type given by the address size: X → BOOL, B → SINT, W → INT,
  D → DINT, L → LINT (raw counts, not engineering units). An input that an A/D channel
  drives is overwritten at the next plant step; `force` it instead.
- `ramp = { target, to, over }`: a linear ramp from the value at `at` to `to` over `over`,
  updated at each sample, of a REAL/LREAL (or integer) variable or of an input address. A
  ramped input is forced (it stays at `to` after the ramp until `unforce`).
- `force = { address = value }`: an input (`%I`) keeps the value: it is re-applied after
  each plant step, after the A/D channels have sampled. A forced output (`%Q`) is written
  to the field before each plant step, so the plant sees it instead of the program's.
- `unforce = [addresses]`: release forces.
- `plant = { state = value }`: set plant states (fault injection, e.g. a broken web).
- `parameters = { name = value }`: change plant parameters from now on (the winder's
  `K_EP`, `J1`, `B1`, `E`, ...: a weaker E/P, a heavier roll; a broken web is
  `plant = { t1 = 0.0 }` with `parameters = { E = 1.0 }`: no tension, and a web of no
  stiffness builds none).
- `channel = { address = { faults } }`: I/O faults. `noise_std` (engineering units, an
  A/D channel: a noisy sensor; 0 removes it), `delay` (a duration, whole plant steps:
  a comm delay on any channel; "T#0s" removes it), `lost = "hold"` / `"zero"` (an
  output module fails: the plant keeps the last value or gets 0; `false` restores it),
  `wire_break = true` / `false` (an analog input's loop cut: the card's 0 mA reading and
  status bits), `card_fault = true` / `false` (the input module fails: its value freezes,
  Error in its status word). A stuck sensor is a `force` of its input.
- `plc = "stop"` / `"run"`: the PLC goes to STOP (no task runs; its outputs take their
  fallbacks: digital outputs FALSE, each analog output its card's `fallback`) and
  starts again with its variables as they were. `restart = "warm"`, `"cold"` or
  `"origin"` (or `{ kind = "warm", off = "T#5s" }`, the PLC off for that time): warm
  keeps RETAIN and PERSISTENT variables, cold only PERSISTENT, origin nothing. Applied
  last in an action.

An action at time `at` takes effect before the first sample step at or after `at`: the
tasks due at that time see it.

Expectations (`kind` and its keys; every kind but `no_fault` and `max_scan_time` has a
`signal`; `from`/`to` bound the window where the kind has one):
- `within`: `low`, `high` — every sample of the window in [low, high].
- `never`: `low` and/or `high` — no sample above `high` or below `low`.
- `settles`: `low`, `high`, `after` (default `from`), `within` — from `after + within`
  to the end of the window, every sample is in [low, high].
- `eventually`: `low` and/or `high` — at least one sample of the window in the band.
- `max_step`: `limit` — |x[k] - x[k-1]| <= limit between consecutive samples.
- `max_scan_time`: `task`, `limit` (duration) — every (modelled) scan of the task whose
  start falls in the window takes at most `limit`.
- `no_fault`: the run ends without a PLC fault. (A fault always fails the scenario: it
  ends the run.)
- `matches_trace`: `trace` (a CSV path relative to the scenario: `time`, then one column
  per signal, the form of a failing run's saved trace), optional `signals` (default:
  every column of the golden trace) and `tolerance` (a number for all signals or
  `{ signal = number }`, `"*"` for the rest; default 0: virtual runs are exact). Every
  golden sample in the window must be within tolerance of the run's sample at the same
  time. `stplc test --update-golden` records the golden traces instead of comparing.
`within`, `never`, `settles` and `eventually` also take `equals` instead of the bounds (a
number, true/false, or an enum value name for an enum variable; for a REAL variable the
number is rounded to REAL first, so `equals = 0.1` matches the REAL 0.1).

Signals are trace column names (`plant.t1`, `Regulator.aqEPVoltage`, `GLOBALS.hmiTension`,
`Simulation.winder.t1` inside an FB instance, `%IW0` raw, `eng.%IW0` engineering units). Samples are taken once per `sample` step, with
the time of the latest plant step in it (t = 0, sample, ..., duration: the tasks due at
`duration` run too). A sample that is not available yet (NaN: an `eng.%QW0` before the
program's first write) is not checked.

Every mistake is reported before anything runs, as a ScenarioError whose text is
`path: error: [[expect]] #2: ...` (or `[scenario]`, `[[action]] #N`). A failed
expectation names its kind, signal and bounds, the time and the value seen:
`within plant.t1 [780, 820] from 80s to 100s: at t = 83.45 s the value was 835.2`.

The package, one concern a module, each depending only on those before it: `text`
(the short texts of numbers and durations that messages use), `file` (the format's data
types, loading and validation), `expectations` (the checks on the recorded samples,
golden traces included), `binding` (a scenario's names resolved against a machine: the
action writers, channel faults, the signal readers), `run` (the run and its result).
This module only gathers the public names and must define nothing.
"""

from .expectations import Failure, check_expectation, read_golden
from .file import Action, Expectation, Scenario, ScenarioError, load_scenario
from .run import (ScenarioResult, bind_scenario, default_project_dir, prepare_scenario,
                  run_bound, run_scenario)

__all__ = ["Action", "Expectation", "Failure", "Scenario", "ScenarioError", "ScenarioResult",
           "bind_scenario", "check_expectation", "default_project_dir", "load_scenario", "prepare_scenario",
           "read_golden", "run_bound", "run_scenario"]
