"""`stplc plot`: the strips chosen from a trace's columns, the PNG written, and the
mistakes (missing column, unreadable trace, empty window) as located messages."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT
from st_runtime.plot import PlotError, plot_trace, strips_for
from st_runtime.trace import TraceError, read_trace

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture
def trace(tmp_path):
    path = tmp_path / "run.csv"
    rows = ["time,plant.p,plant.v2ref,plant.v2,plant.t1,Regulator.out"]
    for k in range(50):
        t = k * 0.01
        rows.append(f"{t!r},{1000.0 * k!r},{0.5 * t!r},{0.49 * t!r},{800.0 + k!r},{k % 2}")
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def test_the_paper_strips_the_trace_has(trace):
    strips = strips_for(read_trace(str(trace)))
    assert [(title, names) for title, _, _, names in strips] == [
        ("Brake pressure", ["plant.p"]),
        ("Speed", ["plant.v2ref", "plant.v2"]),        # no plant.v1 in this trace
        ("Web tension", ["plant.t1"]),
    ]


def test_chosen_signals_one_strip_each_and_shared(trace):
    strips = strips_for(read_trace(str(trace)), ["plant.t1", "plant.v2+plant.v2ref"])
    assert [names for *_, names in strips] == [["plant.t1"], ["plant.v2", "plant.v2ref"]]
    with pytest.raises(PlotError, match="the trace has no column 'plant.x'"):
        strips_for(read_trace(str(trace)), ["plant.x"])


def test_a_png_is_written(trace, tmp_path):
    out = tmp_path / "fig.png"
    assert plot_trace(str(trace), str(out), start=0.1, end=0.3) == 3
    assert out.read_bytes()[:8] == PNG_MAGIC
    with pytest.raises(PlotError, match="no samples in the chosen time window"):
        plot_trace(str(trace), str(out), start=5.0)


def test_npz_traces_read_like_csv(trace, tmp_path):
    columns = read_trace(str(trace))
    npz = tmp_path / "run.npz"
    np.savez(npz, **{name: np.array(values) for name, values in columns.items()})
    assert read_trace(str(npz)) == columns


def test_unreadable_traces_are_located(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("time,a\n0.0,1\n0.01\n", encoding="utf-8")
    with pytest.raises(TraceError, match=r"bad.csv:3: error: 1 fields, the header has 2"):
        read_trace(str(bad))
    bad.write_text("t,a\n", encoding="utf-8")
    with pytest.raises(TraceError, match=r"bad.csv:1: error: a trace starts with a 'time'"):
        read_trace(str(bad))


def test_cli_plot(trace, tmp_path):
    out = tmp_path / "cli.png"
    done = subprocess.run([sys.executable, "-m", "st_runtime", "plot", str(trace), "-o", str(out),
                           "--from", "100ms", "--title", "run"], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"wrote {out} (3 strips)"
    assert out.read_bytes()[:8] == PNG_MAGIC
    missing = subprocess.run([sys.executable, "-m", "st_runtime", "plot", str(tmp_path / "no.csv"),
                              "-o", str(out)], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert missing.returncode == 1 and "no.csv: error: cannot read the trace" in missing.stderr
    assert "Traceback" not in missing.stderr


def test_a_trace_cut_off_mid_row_is_read_without_its_last_row(tmp_path):
    """A recording killed while writing leaves half a row and no final newline: the whole
    rows before it are read (a short row elsewhere is still an error)."""
    from st_runtime.trace import TraceError, read_trace

    cut = tmp_path / "cut.csv"
    cut.write_text("time,plant.t1\n0.0,1.0\n0.01,2.0\n0.0")
    assert read_trace(str(cut)) == {"time": [0.0, 0.01], "plant.t1": [1.0, 2.0]}
    broken = tmp_path / "broken.csv"
    broken.write_text("time,plant.t1\n0.0\n0.01,2.0\n")
    with pytest.raises(TraceError, match="broken.csv:2:"):
        read_trace(str(broken))


def test_an_inverted_time_window_is_said_to_be_inverted(tmp_path):
    from st_runtime.plot import PlotError, plot_trace

    trace = tmp_path / "t.csv"
    trace.write_text("time,plant.t1\n0.0,1.0\n")
    with pytest.raises(PlotError, match="inverted"):
        plot_trace(str(trace), str(tmp_path / "t.png"), start=3.0, end=1.0)


def test_a_projects_units_label_the_chosen_strips():
    """programs/tank: the plant's units (plant.h in m), [hmi.units], a channel's
    engineering value in its signal's unit, raw words in counts."""
    from st_runtime.plot import project_units, unit_of

    units = project_units(ROOT / "programs" / "tank" / "stplc.toml")
    assert units["plant.h"] == "m" and units["plant.flow_in"] == "m3/h"
    assert units["GLOBALS.hmiLevelSetpoint"] == "m"
    columns = {"time": [0.0], "plant.h": [1.0], "GLOBALS.hmiLevelSetpoint": [1.2],
               "plant.pump_speed": [50.0], "%IW0": [100.0]}
    strips = strips_for(columns, ["plant.h+GLOBALS.hmiLevelSetpoint", "plant.pump_speed",
                                  "%IW0", "plant.h+plant.pump_speed"], units)
    assert [(title, unit) for title, unit, _, _ in strips] == [
        ("plant.h + hmiLevelSetpoint", "m"), ("plant.pump_speed", "%"), ("%IW0", "counts"),
        ("plant.h + plant.pump_speed", "")]            # no common unit: none shown
    assert unit_of("Control.level", units) == ""


def test_whole_number_signals_are_steps_and_shared_lines_stay_visible(trace, tmp_path,
                                                                     monkeypatch):
    """Regulator.out (0/1) is drawn as steps; of two lines in a strip the first is wider
    and the second dashed, so one lying on the other still shows."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kept = []
    monkeypatch.setattr(plt, "close", kept.append)
    plot_trace(str(trace), str(tmp_path / "f.png"), ["Regulator.out", "plant.v2+plant.v2ref"])
    (figure,) = kept
    steps, speeds = figure.axes
    assert steps.lines[0].get_drawstyle() == "steps-post"
    first, second = speeds.lines
    assert first.get_drawstyle() == "default"
    assert first.get_linewidth() > second.get_linewidth()
    assert (first.get_linestyle(), second.get_linestyle()) == ("-", "--")
    assert [line.get_label() for line in speeds.lines] == ["plant.v2", "plant.v2ref"]
