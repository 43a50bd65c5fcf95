"""Plants written as equations (plant/equations.py): the language parsed, its mistakes
located as stplc locates ST mistakes, values against hand computation, and the paper's
winder written as equations against plant/winder.py."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from plant import winder
from plant.equations import EquationError, EquationFault, load_equations
from plant.equations_syntax import Origin, parse_equations
from plant.integrators import Integrator, stability_report
from plant.model import Plant

HERE = Path(__file__).resolve().parent
WINDER_EQUATIONS = HERE / "equations" / "winder.toml"

TANK = '''\
name = "tank"
states = { h = 0.2 }
inputs = { u = 0.0 }
parameters = { area = 1.0, q_max = 0.02, k = 0.01 }
units = { h = "m", u = "1", q_out = "m3/s" }
text = """
der(h) = (limit(0, u, 1) * q_max - q_out) / area   # inflow less outflow
q_out = k * sqrt(max(h, 0))
"""
'''


def model_of(text: str, path: str = "model.toml"):
    return load_equations(text, path)


def errors(text: str, path: str = "model.toml") -> str:
    with pytest.raises(EquationError) as info:
        load_equations(text, path)
    return str(info.value)


def plant_text(equations: str, states: str = "x = 1.0", inputs: str = "u = 0.0",
               parameters: str = "a = 2.0") -> str:
    return (f"states = {{ {states} }}\ninputs = {{ {inputs} }}\n"
            f"parameters = {{ {parameters} }}\ntext = \"\"\"\n{equations}\"\"\"\n")


# ---------------------------------------------------------------- parsing


def test_statements_parse_with_comments_and_continued_lines():
    text = "# a comment\nder(x) = (a\n   + b)  # more\n\ny = -x^2 + if(a > b and not a < 2, 1e-3, .5)\n"
    statements, diags = parse_equations(text, Origin("m", 10, 1))
    assert diags == []
    assert [st.label for st in statements] == ["der(x)", "y"]
    assert statements[0].span.line == 11 and statements[1].span.line == 14


@pytest.mark.parametrize("expr, value", [
    ("-2^2", -4.0), ("2^3^2", 512.0), ("2 ** -1", 0.5), ("7 - 2 - 1", 4.0),
    ("8 / 4 / 2", 1.0), ("1 + 2 * 3", 7.0), ("(1 + 2) * 3", 9.0),
    ("if(1 < 2, 10, 20)", 10.0), ("if(1 == 2 or 3 != 3, 10, 20)", 20.0),
    ("if(not (1 >= 2), 1, 0)", 1.0), ("if(2 <> 2, 1, 0)", 0.0),
    ("min(3, 1, 2)", 1.0), ("max(3, 1, 5)", 5.0), ("limit(0, 1.5, 1)", 1.0),
    ("limit(0, -1, 1)", 0.0), ("limit(0, 0.25, 1)", 0.25), ("abs(-3)", 3.0),
    ("sign(-0.5)", -1.0), ("sign(0)", 0.0), ("sign(4)", 1.0), ("sqrt(16)", 4.0),
    ("exp(0)", 1.0), ("ln(exp(2))", 2.0), ("sin(pi / 2)", 1.0), ("cos(0)", 1.0),
    ("tanh(0)", 0.0), ("atan2(1, 1) * 4", math.pi), ("hypot(3, 4)", 5.0),
])
def test_expression_values_agree_with_hand_computation(expr, value):
    model = model_of(plant_text(f"der(x) = 0\ny = {expr}\n"))
    assert model().output([1.0], {"u": 0.0})["y"] == pytest.approx(value, rel=1e-15)


def test_a_tank_by_hand():
    model = model_of(TANK, "tank.toml")
    plant = model()
    assert isinstance(plant, Plant) and type(plant).__name__ == "Tank"
    assert plant.states == ("h",) and plant.inputs == ("u",)
    assert plant.outputs == ("h", "q_out")
    assert model.units == {"h": "m", "u": "1", "q_out": "m3/s"}
    assert model.default_inputs == {"u": 0.0} and plant.initial_state() == [0.2]
    q_out = 0.01 * math.sqrt(0.2)
    assert plant.derivatives(0.0, [0.2], {"u": 0.5}) == [(0.5 * 0.02 - q_out) / 1.0]
    assert plant.derivatives(0.0, [0.2], {"u": 3.0}) == [(1.0 * 0.02 - q_out) / 1.0]
    assert plant.output([0.2], {"u": 0.5}) == {"h": 0.2, "q_out": q_out}
    # parameters from the factory and from set_parameters
    bigger = model({"area": 2.0}, initial={"h": 0.5})
    assert bigger.initial_state() == [0.5]
    assert bigger.derivatives(0.0, [0.2], {"u": 0.5}) == [(0.5 * 0.02 - q_out) / 2.0]
    bigger.set_parameters({"k": 0.0})
    assert bigger.derivatives(0.0, [0.2], {"u": 0.5}) == [0.5 * 0.02 / 2.0]
    assert bigger.tunable_parameters() == ("area", "q_max", "k")
    with pytest.raises(ValueError, match="no parameter 'volume'"):
        model({"volume": 1.0})
    with pytest.raises(ValueError, match="must be a number"):
        plant.set_parameters({"k": "big"})
    with pytest.raises(ValueError, match="no state 'x'"):
        model(initial={"x": 1.0})


def test_the_tank_integrates_on_the_scalar_path_like_the_list_path():
    plant = model_of(TANK)()
    assert plant.scalar_rates() is not None
    fast = Integrator(plant, 0.1)
    for _ in range(100):
        fast.step({"u": 0.7})
    slow_plant = model_of(TANK)()
    slow_plant.scalar_rates = lambda: None
    slow = Integrator(slow_plant, 0.1)
    for _ in range(100):
        slow.step({"u": 0.7})
    assert fast.x == slow.x


def test_tables_with_units_files_and_text_files(tmp_path):
    (tmp_path / "tank.eq").write_text("der(h) = -k * h\nrate = k * h\n")
    table = {"states": {"h": {"initial": 2.0, "unit": "m"}},
             "parameters": {"k": {"value": 0.5, "unit": "1/s"}}, "text_file": "tank.eq",
             "units": {"rate": "m/s"}}
    model = load_equations(table, tmp_path / "stplc.toml")
    assert model.units == {"h": "m", "k": "1/s", "rate": "m/s"}
    assert model().derivatives(0.0, [2.0], {}) == [-1.0]
    (tmp_path / "model.toml").write_text(TANK)
    assert load_equations({"file": "model.toml"}, tmp_path / "stplc.toml").states == ("h",)


def test_conditions_as_outputs_are_one_or_zero():
    plant = model_of(plant_text("der(x) = -x\nhigh = x > a\n"))()
    assert plant.output([3.0], {"u": 0.0})["high"] == 1.0
    assert plant.output([1.0], {"u": 0.0})["high"] == 0.0


def test_only_the_generated_text_is_executed():
    """User text is parsed, never evaluated: Python's names are unknown names here."""
    assert "unknown function '__import__'" in errors(plant_text("der(x) = __import__(x)\n"))
    assert "unknown name 'os'" in errors(plant_text("der(x) = os\n"))
    assert "P001" in errors(plant_text("der(x) = x.real\n"))


# ---------------------------------------------------------------- located errors


def test_errors_are_rendered_like_st_diagnostics(tmp_path):
    path = tmp_path / "stplc.toml"
    path.write_text('[plant]\nmodel = "equations"\n[plant.equations]\nstates = { h = 0.2 }\n'
                    'parameters = { k = 1.0 }\ntext = """\nder(h) = -k * hh\n"""\n')
    import tomllib
    table = tomllib.loads(path.read_text())["plant"]["equations"]
    with pytest.raises(EquationError) as info:
        load_equations(table, path)
    assert str(info.value) == (f"{path}:7:15: error[P002]: unknown name 'hh'\n"
                               "  |\n7 | der(h) = -k * hh\n  |               ^^\n"
                               "  = note: did you mean 'h'?")
    [diag] = info.value.diagnostics
    assert (diag.code, diag.span.line, diag.span.column) == ("P002", 7, 15)


@pytest.mark.parametrize("equations, code, line, column, message", [
    ("der(x) = 1 +\n", "P001", 5, 13, "unexpected end of the line"),
    ("der(x) = a\nder(x) = 2\n", "P005", 6, 5, "der(x) is given twice"),
    ("der(x) = a\ny = 1\ny = 2\n", "P005", 7, 1, "output 'y' is assigned twice"),
    ("der(x) = a\nder(u) = 1\n", "P004", 6, 5, "der(u): 'u' is an input, not a state"),
    ("der(x) = a\nder(z) = 1\n", "P004", 6, 5, "'z' is not declared, not a state"),
    ("der(x) = a\nx = 1\n", "P007", 6, 1, "'x' is a state and cannot be assigned"),
    ("der(x) = a\na = 1\n", "P007", 6, 1, "'a' is a parameter and cannot be assigned"),
    ("der(x) = y\ny = z + 1\nz = 2 * y\n", "P006", 6, 1, "algebraic loop between outputs: y -> z -> y"),
    ("der(x) = a\ny = y\n", "P006", 6, 1, "algebraic loop between outputs: y -> y"),
    ("der(x) = sqrt(1, 2)\n", "P008", 5, 10, "sqrt() takes 1 argument, not 2"),
    ("der(x) = if(x, 1, 2)\n", "P008", 5, 13, "the first argument of if() needs a condition"),
    ("der(x) = x > 1\n", "P008", 5, 10, "der(x) needs a number, not a condition"),
    ("der(x) = (x > 1) + 1\n", "P008", 5, 11, "'+' needs a number, not a condition"),
    ("der(x) = foo(x)\n", "P002", 5, 10, "unknown function 'foo'"),
    ("der(x) = sqrt\n", "P002", 5, 10, "'sqrt' is a function"),
])
def test_each_mistake_is_located(equations, code, line, column, message):
    text = errors(plant_text(equations))
    first = text.splitlines()[0]
    assert first.startswith(f"model.toml:{line}:{column}: error[{code}]: "), text
    assert message in first, text


def test_a_state_without_its_equation_is_located_at_its_declaration():
    text = errors(plant_text("der(x) = 1\n", states="x = 1.0, level = 0.0"))
    assert text.splitlines()[0] == \
        "model.toml:1:21: error[P003]: state 'level' has no equation der(level) = ..."


@pytest.mark.parametrize("text, message", [
    ('states = { x = 1 }\ntext = "der(x) = 1"\ncolour = 1\n', "unknown key 'colour'"),
    ('states = { x = "one" }\ntext = "der(x) = 1"\n', "state 'x' must be a number"),
    ('states = { x = 1 }\ninputs = { x = 2 }\ntext = "der(x) = 1"\n', "declared twice"),
    ('states = { x = 1 }\n', "needs either 'text'"),
    ('inputs = { u = 1 }\ntext = "y = u"\n', "at least one state"),
    ('states = { pi = 1 }\ntext = "der(pi) = 1"\n', "reserved name"),
    ('states = { x = 1 }\nunits = { q = "m" }\ntext = "der(x) = 1"\n', "'q' is not a state"),
    ('states = { x = 1 \n', "not a TOML file"),
])
def test_table_mistakes_are_named(text, message):
    assert message in errors(text)


def test_faults_are_located_at_the_failing_expression():
    plant = model_of(plant_text("der(x) = sqrt(x) + 1 / u\n"), "m.toml")()
    with pytest.raises(EquationFault) as info:
        plant.derivatives(0.0, [-1.0], {"u": 1.0})
    assert info.value.render() == "m.toml:5:10: fault: sqrt(-1) has no value in der(x)"
    with pytest.raises(EquationFault) as info:
        plant.derivatives(0.0, [1.0], {"u": 0.0})
    assert info.value.render() == "m.toml:5:20: fault: division by zero in der(x) (1 / 0)"
    # an if() branch not taken is not evaluated
    lazy = model_of(plant_text("der(x) = if(a > 0, 1, sqrt(-a))\n"))()
    assert lazy.derivatives(0.0, [1.0], {"u": 0.0}) == [1.0]
    # a constant of the parameters that fails does so when the plant is made
    with pytest.raises(EquationFault, match="sqrt"):
        model_of(plant_text("der(x) = sqrt(a) * x\n"))({"a": -4.0})


# ---------------------------------------------------------------- the winder


def winder_pair():
    """plant/winder.py and tests/equations/winder.toml with the documented parameters:
    the paper's model on both sides (motor-like brake, elastic span, constant R1)."""
    params = winder.load_params()
    assert params.paper_model
    model = load_equations(WINDER_EQUATIONS.read_text(encoding="utf-8"), WINDER_EQUATIONS)
    values = {name: getattr(params, name) for name in model.parameters}
    return winder.Winder(params), model(values)


STEPS = [(0.0, {"V": 0.0, "v2ref": 0.0}), (0.5, {"V": 3.0, "v2ref": 0.0}),
         (2.0, {"V": 3.0, "v2ref": 10.0}), (8.0, {"V": 2.5, "v2ref": 25.0}),
         (14.0, {"V": 4.0, "v2ref": 5.0})]


def inputs_at(t: float) -> dict:
    return [u for start, u in STEPS if t >= start - 1e-12][-1]


def test_the_winder_as_equations_follows_plant_winder_for_20_seconds():
    """Step inputs on V and v2ref, RK4 at 10 ms, 20 s: the state trajectories agree to
    1e-9 relative (of each state's largest magnitude over the run). Both evaluate the
    same operations in the same order, so in practice they agree to the last bit."""
    ref, eq = winder_pair()
    a, b = Integrator(ref, 0.01), Integrator(eq, 0.01)
    worst = 0.0
    scale = [0.0] * 5
    diffs = [0.0] * 5
    for k in range(2000):
        u = inputs_at(k * 0.01)
        xa, xb = a.step(u), b.step(u)
        for i in range(5):
            scale[i] = max(scale[i], abs(xa[i]))
            diffs[i] = max(diffs[i], abs(xa[i] - xb[i]))
    worst = max(d / s for d, s in zip(diffs, scale))
    assert min(scale) > 0.0
    assert worst <= 1e-9
    assert a.x == b.x            # the same arithmetic: bit for bit
    out_a, out_b = a.output(inputs_at(20.0)), b.output(inputs_at(20.0))
    assert {k: out_b[k] for k in out_a} == out_a


def test_the_winder_as_equations_has_the_winder_s_stability_report():
    ref, eq = winder_pair()
    top = winder.steady_state(ref.params, 25.0, 800.0)
    x = [top.states()[name] for name in ref.states]
    r_ref = stability_report(ref, x, top.inputs(), 0.01)
    r_eq = stability_report(eq, x, top.inputs(), 0.01)
    assert r_eq.fastest == pytest.approx(r_ref.fastest, rel=1e-6)


# ------------------------------------------------------- the winder with a slack web

WINDER_SLACK_EQUATIONS = HERE / "equations" / "winder_slack.toml"


def slack_winder_pair():
    """plant/winder.py with the slack web (and the paper's motor-like brake, which the
    equations can write) and tests/equations/winder_slack.toml, both at 25 m/s, 800 N."""
    from dataclasses import replace

    params = replace(winder.load_params(), web_model="slack")
    model = load_equations(WINDER_SLACK_EQUATIONS.read_text(encoding="utf-8"),
                           WINDER_SLACK_EQUATIONS)
    top = winder.steady_state(params, 25.0, 800.0).states()
    hybrid = winder.Winder(params, initial=top)
    continuous = model({name: getattr(params, name) for name in model.parameters},
                       initial={**{k: v for k, v in top.items() if k != "t1"}, "q": top["t1"]})
    return hybrid, continuous


# (start s, V, v2ref): a speed step down under full brake (the windup stops faster than
# the unwind: slack), the brake back (the slack is taken up: a snap and bounces), then a
# second stop.
SLACK_STEPS = [(0.0, 3.012, 25.0), (2.0, 10.0, 22.0), (8.0, 3.0, 22.0), (20.0, 10.0, 10.0),
               (30.0, 4.0, 10.0)]


def test_the_slack_web_as_equations_follows_the_hybrid_plant():
    """The hybrid plant keeps t1 and slack and switches between them at step ends; the
    equations keep one state q (tension, or −EA/L × slack) with t1 = max(q, 0). Both
    integrate the same continuous law, (10) at max(q, 0), so over 40 s of slack, take-up
    snaps (up to 46 kN) and bounces at 10 ms the tension, the slack and the speeds agree
    to 1e-9 relative of each signal's largest magnitude (what is left is the rounding of
    the two representations of one length)."""
    hybrid, continuous = slack_winder_pair()
    assert hybrid.states[-1] == "slack" and continuous.states[2] == "q"
    a, b = Integrator(hybrid, 0.01), Integrator(continuous, 0.01)
    signals = ("t1", "slack", "v1", "v2", "p", "n")
    scale = dict.fromkeys(signals, 0.0)
    diffs = dict.fromkeys(signals, 0.0)
    switches, was_slack = 0, False
    for k in range(4000):
        V, v2ref = [(V, r) for start, V, r in SLACK_STEPS if k * 0.01 >= start - 1e-12][-1]
        u = {"V": V, "v2ref": v2ref}
        out_a, out_b = hybrid.output(a.step(u), u), continuous.output(b.step(u), u)
        for name in signals:
            scale[name] = max(scale[name], abs(out_a[name]))
            diffs[name] = max(diffs[name], abs(out_a[name] - out_b[name]))
        assert out_a["t1"] >= 0.0 and out_b["t1"] >= 0.0
        switches += (a.x[-1] > 0.0) != was_slack
        was_slack = a.x[-1] > 0.0
    assert switches >= 6 and scale["slack"] > 50.0 and scale["t1"] > 20000.0
    worst = max(diffs[name] / scale[name] for name in signals)
    assert worst <= 1e-9, diffs
