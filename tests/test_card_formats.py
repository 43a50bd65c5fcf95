"""Analog input cards as real cards are (st_runtime/io/card_formats.py, adc.py): the
Siemens S7 value format at its documented thresholds, the status word of a Beckhoff
analog input channel, a wire break and a card fault from a scenario, and the located
mistakes.

The expected codes are worked out by hand from the S7 module manuals' tables for the
4..20 mA range (nominal 0..27648 = 100 %, overrange to 32511 = 117.589 %, 32767 above;
underrange to -4864 = -17.593 %, -32768 below; n bits + sign step by 2**(15 - n) units)
and from Beckhoff's status word (bit 0 Underrange, bit 1 Overrange, bit 6 Error, Error
set with either): here a 4..20 mA force transmitter of 0..2000 N, so 1 mA is 125 N and
0 mA is -500 N."""

from __future__ import annotations

import math
import random
from pathlib import Path

import pytest

from conftest import channel_fault_scenario

from st_runtime.cli import main
from st_runtime.io import AnalogInput
from st_runtime.io.adc import NotANumber
from st_runtime.runtime.image import ProcessImage
from st_runtime.scenario import ScenarioError, prepare_scenario, run_scenario

UNDERRANGE, OVERRANGE, ERROR = 0x0001, 0x0002, 0x0040


def s7_card(**changes) -> AnalogInput:
    """A Siemens-format input of 0..2000 N (4..20 mA) at %IW0, its status at %IW2."""
    arguments = dict(address="%IW0", signal="f", eng_min=0.0, eng_max=2000.0,
                     format="siemens", status="%IW2")
    arguments.update(changes)
    return AnalogInput(**arguments)


def line_card(**changes) -> AnalogInput:
    """A linear input of 0..2000 N on 0..32767 counts at %IW0, its status at %IW2."""
    arguments = dict(address="%IW0", signal="f", eng_min=0.0, eng_max=2000.0, raw_min=0,
                     raw_max=32767, status="%IW2")
    arguments.update(changes)
    return AnalogInput(**arguments)


def sampled(card: AnalogInput, newtons: float, image: ProcessImage) -> tuple[int, int]:
    """(the value as the program reads it (INT), the status word) of one sample."""
    card.plant_step(newtons, 0.0)
    card.sample(image.field)
    return (image.field.read_address(card.address, "INT"),
            image.field.read_address(card.status, "WORD"))


def newtons_at(code: float) -> float:
    """The force at an S7 code of the 0..2000 N range (the inverse of 27648 = 2000 N)."""
    return 2000.0 * code / 27648


# ------------------------------------------------------------ the Siemens format


@pytest.mark.parametrize("newtons, code", [
    (0.0, 0),                      # 4 mA
    (500.0, 6912),                 # 25 %: 8 mA
    (1000.0, 13824),               # 50 %: 12 mA
    (1500.0, 20736),               # 75 %: 16 mA (the manuals' 5100h)
    (2000.0, 27648),               # 100 %: 20 mA
    (2000.0 * 1.1759, 32511),      # 117.59 % (32511.28): the top of the overrange
    (newtons_at(32511), 32511),
    (newtons_at(32512), 32767),    # 117.593 %: overflow
    (3000.0, 32767),               # 28 mA
    (math.inf, 32767),
    (-2000.0 * 0.1759, -4863),     # -17.59 % (-4863.28)
    (newtons_at(-4864), -4864),    # -17.593 %: the bottom of the underrange (1.185 mA)
    (newtons_at(-4865), -32768),   # below it: underflow
    (-500.0, -32768),              # 0 mA
    (-math.inf, -32768),
])
def test_siemens_codes_at_the_documented_thresholds(newtons, code):
    assert s7_card().raw_for(newtons) == code


def test_siemens_values_are_not_clamped_to_the_nominal_range():
    image = ProcessImage()
    card = s7_card()
    assert sampled(card, 2200.0, image) == (30413, 0)     # 110 %: 30412.8, overrange
    assert sampled(card, -200.0, image) == (-2765, 0)     # -10 %: -2764.8, underrange
    assert card.reading == pytest.approx(-200.0 * 2765 / 2764.8)


def test_the_siemens_resolution_steps_by_units_left_justified():
    card = s7_card(bits=12)                     # 12 bits + sign: 8 units a step
    assert card.step == 8.0
    assert card.resolution == pytest.approx(8 * 2000.0 / 27648)
    assert card.raw_for(newtons_at(13827.9)) == 13824      # 1728.49 steps: down
    assert card.raw_for(newtons_at(13828.1)) == 13832      # 1728.51 steps: up
    assert card.raw_for(newtons_at(32504)) == 32504        # the last step below 32511
    assert card.raw_for(newtons_at(32508.1)) == 32767      # rounds to 32512: overflow
    assert card.raw_for(newtons_at(-4.1)) == -8            # FFF8h
    assert s7_card(bits=8).raw_for(newtons_at(-4864)) == -4864   # 38 steps of 128
    assert s7_card(bits=15).step == 1.0


def test_siemens_defaults_and_the_raw_key():
    card = s7_card(raw_min=0, raw_max=27648)
    assert (card.scale.raw_min, card.scale.raw_max) == (0, 27648)
    assert s7_card().scale.raw_max == 27648
    assert s7_card(type_name="DINT", address="%ID0", status="%IW4").raw_for(3000.0) == 32767


@pytest.mark.parametrize("changes, message", [
    (dict(raw_min=0, raw_max=32767), r"the Siemens format's raw range is 0..27648 "
                                     r"\(the nominal range; leave raw out\), not \[0, 32767\]"),
    (dict(raw_min=0), "the Siemens format's raw range is 0..27648"),
    (dict(type_name="UINT"), "codes run from -32768 to 32767: the raw value must be INT"),
    (dict(bits=16), r"an S7 module has a resolution of 8..15 bits \+ sign, not 16"),
    (dict(bits=7), "8..15 bits"),
    (dict(format="s7"), r"%IW0 \(signal 'f'\): format must be \"linear\" or \"siemens\""),
])
def test_siemens_argument_mistakes(changes, message):
    with pytest.raises(ValueError, match=message):
        s7_card(**changes)


def test_a_siemens_card_has_no_reading_for_nan():
    with pytest.raises(NotANumber):
        s7_card().raw_for(math.nan)


# ------------------------------------------------------------ the status word


def test_the_linear_status_word_marks_a_clamped_value():
    image = ProcessImage()
    card = line_card()
    assert sampled(card, 1000.0, image) == (16384, 0)
    assert sampled(card, 0.0, image) == (0, 0)                 # at the range: not clamped
    assert sampled(card, 2000.0, image) == (32767, 0)
    assert sampled(card, -0.001, image) == (0, UNDERRANGE | ERROR)
    assert sampled(card, 2000.001, image) == (32767, OVERRANGE | ERROR)
    assert card.status_word == OVERRANGE | ERROR
    assert sampled(card, 1999.0, image) == (32751, 0)          # 32750.6: clears again


def test_the_siemens_status_word_marks_overflow_and_underflow_only():
    image = ProcessImage()
    card = s7_card()
    assert sampled(card, newtons_at(32511), image) == (32511, 0)    # overrange: a value
    assert sampled(card, newtons_at(32512), image) == (32767, OVERRANGE | ERROR)
    assert sampled(card, newtons_at(-4864), image) == (-4864, 0)
    assert sampled(card, newtons_at(-4865), image) == (-32768, UNDERRANGE | ERROR)


def test_a_status_word_leaves_the_values_as_they_were():
    """The linear format with a status word converts as it does without one, noise
    and filter included: the same values, the same draws."""
    image, plain_image = ProcessImage(), ProcessImage()
    card = line_card(noise_std=30.0, filter_tau=0.05, bits=12, seed=7)
    plain = line_card(noise_std=30.0, filter_tau=0.05, bits=12, seed=7, status=None)
    assert plain.addresses == ("%IW0",) and card.addresses == ("%IW0", "%IW2")
    signal = random.Random(1)
    for _ in range(500):
        newtons = signal.uniform(-300.0, 2300.0)
        for c, field in ((card, image.field), (plain, plain_image.field)):
            c.plant_step(newtons, 0.01)
            c.sample(field)
        assert card.raw == plain.raw
    assert plain.status_word is None
    assert plain_image.field.read_address("%IW2") == 0        # nothing written there


# ------------------------------------------------------------ wire break, card fault


@pytest.mark.parametrize("make, broken", [
    (line_card, (0, UNDERRANGE | ERROR)),
    (lambda: line_card(raw_min=6400, raw_max=32000), (6400, UNDERRANGE | ERROR)),
    (s7_card, (-32768, UNDERRANGE | ERROR)),
])
def test_a_wire_break_reads_the_bottom_until_mended(make, broken):
    image, card = ProcessImage(), make()
    healthy = sampled(card, 1000.0, image)
    card.set_faults(wire_break=True)
    assert sampled(card, 1000.0, image) == broken
    assert sampled(card, 1500.0, image) == broken
    card.set_faults(wire_break=False)
    assert sampled(card, 1000.0, image) == healthy


def test_the_siemens_wire_break_is_the_0_mA_reading():
    assert s7_card().broken_wire_raw == s7_card().raw_for(-500.0) == -32768


@pytest.mark.parametrize("make, value", [(line_card, 16384), (s7_card, 13824)])
def test_a_card_fault_freezes_the_value_and_sets_error(make, value):
    image, card = ProcessImage(), make()
    assert sampled(card, 1000.0, image) == (value, 0)
    card.set_faults(card_fault=True)
    assert sampled(card, 1500.0, image) == (value, ERROR)
    assert sampled(card, -900.0, image) == (value, ERROR)
    card.set_faults(card_fault=False)
    assert sampled(card, 1000.0, image) == (value, 0)


def test_a_card_without_a_status_word_shows_the_faults_in_its_value():
    image = ProcessImage()
    card = line_card(status=None, raw_min=6400, raw_max=32000)
    card.plant_step(1000.0, 0.0)
    assert card.sample(image.field) == 19200
    card.set_faults(wire_break=True)
    assert card.sample(image.field) == 6400
    card.set_faults(wire_break=False, card_fault=True)
    card.plant_step(2000.0, 0.01)
    assert card.sample(image.field) == 6400                   # the last sample, frozen
    card.set_faults(card_fault=False)
    assert card.sample(image.field) == 32000
    with pytest.raises(ValueError, match="wire_break is true or false, not 'yes'"):
        card.set_faults(wire_break="yes")


# ------------------------------------------------------------ in a project


PROJECT = """
[project]
name = "cards"
sources = ["cards.st"]

[plant]
model = "equations"
task = "Fast"

[plant.equations]
states = { f = 1000.0 }          # N, held: a scenario's plant action moves it
inputs = { valve = 0.0 }
text = '''
der(f) = 0.0
'''

[[analog_inputs]]
address = "%IW0"
signal = "f"
range = [0.0, 2000.0]
format = "siemens"
status = "%IW2"

[[analog_inputs]]
address = "%IW4"
signal = "f"
range = [0.0, 2000.0]
raw = [0, 32767]
status = "%IW6"

[[digital_outputs]]
address = "%QX8.0"
signal = "valve"
"""

PROGRAM = """
PROGRAM Cards
VAR
    s7Force AT %IW0 : INT;
    s7Status AT %IW2 : WORD;
    lineForce AT %IW4 : INT;
    lineStatus AT %IW6 : WORD;
    valve AT %QX8.0 : BOOL;
    wireBroken : BOOL;
    cardFailed : BOOL;
END_VAR
wireBroken := s7Force = -32768 AND (s7Status AND 16#0041) = 16#0041;
cardFailed := (lineStatus AND 16#0043) = 16#0040;
valve := NOT wireBroken;
END_PROGRAM

CONFIGURATION Bench
    RESOURCE Cpu ON PLC
        TASK Fast (INTERVAL := T#10ms, PRIORITY := 0);
        PROGRAM Control WITH Fast : Cards;
    END_RESOURCE
END_CONFIGURATION
"""

FAULTS = """
[scenario]
duration = "T#5s"
sample = "T#50ms"
[[action]]
at = "T#1s"
channel = { "%IW0" = { wire_break = true }, "%IW4" = { wire_break = true } }
[[action]]
at = "T#2s"
channel = { "%IW0" = { wire_break = false }, "%IW4" = { wire_break = false } }
[[action]]
at = "T#3s"
plant = { f = 1500.0 }
channel = { "%IW0" = { card_fault = true }, "%IW4" = { card_fault = true, delay = "T#20ms" } }
[[action]]
at = "T#4s"
channel = { "%IW0" = { card_fault = false }, "%IW4" = { card_fault = false } }
"""

# (signal, value, from, to): 1000 N is 13824 and 16384 (16383.5 halves up), 1500 N
# 20736 and 24575 (24575.25); a broken wire -32768 and 0 with status 41h, a failed card
# the last sample with 40h.
EXPECTED = [
    ("Control.s7Force", 13824, "0s", "950ms"), ("Control.lineForce", 16384, "0s", "950ms"),
    ("Control.s7Status", 0, "0s", "950ms"), ("Control.lineStatus", 0, "0s", "950ms"),
    ("Control.s7Force", -32768, "1050ms", "1950ms"), ("Control.s7Status", 65, "1050ms", "1950ms"),
    ("Control.lineForce", 0, "1050ms", "1950ms"), ("Control.lineStatus", 65, "1050ms", "1950ms"),
    ("Control.wireBroken", True, "1050ms", "1950ms"), ("plant.valve", 0.0, "1100ms", "1950ms"),
    ("Control.s7Force", 13824, "2050ms", "2950ms"), ("Control.wireBroken", False, "2050ms", "5s"),
    ("plant.f", 1500.0, "3050ms", "5s"),
    ("Control.s7Force", 13824, "3050ms", "3950ms"), ("Control.s7Status", 64, "3050ms", "3950ms"),
    ("Control.lineForce", 16384, "3050ms", "3950ms"), ("Control.cardFailed", True, "3050ms", "3950ms"),
    ("Control.s7Force", 20736, "4050ms", "5s"), ("Control.lineForce", 24575, "4100ms", "5s"),
    ("Control.s7Status", 0, "4050ms", "5s"), ("Control.cardFailed", False, "4050ms", "5s"),
]


def scenario_text() -> str:
    expectations = "".join(
        f'[[expect]]\nkind = "within"\nsignal = "{signal}"\n'
        f'equals = {str(value).lower()}\nfrom = "{start}"\nto = "{end}"\n'
        for signal, value, start, end in EXPECTED)
    return FAULTS + expectations


@pytest.fixture
def project(tmp_path: Path) -> Path:
    folder = tmp_path / "cards"
    folder.mkdir()
    (folder / "stplc.toml").write_text(PROJECT, encoding="utf-8")
    (folder / "cards.st").write_text(PROGRAM, encoding="utf-8")
    return folder


def test_a_scenario_breaks_a_wire_and_fails_a_card(project: Path):
    path = project / "faults.toml"
    path.write_text(scenario_text(), encoding="utf-8")
    result = run_scenario(path, project_dir=project)
    assert result.passed, [str(f) for f in result.failures]


def test_the_scenario_fails_when_a_fault_is_left_out(project: Path):
    path = project / "faults.toml"
    path.write_text(scenario_text().replace("card_fault = true, ", ""), encoding="utf-8")
    failures = [str(f) for f in run_scenario(path, project_dir=project).failures]
    assert failures and all("lineForce" in f or "lineStatus" in f or "cardFailed" in f
                            for f in failures), failures


@pytest.mark.parametrize("edit, message", [
    (('format = "siemens"', 'format = "s7"'),
     "[[analog_inputs]] #1: %IW0 (signal 'f'): format must be \"linear\" or \"siemens\""),
    (('status = "%IW6"', 'status = "%IW2"'),
     "[[analog_inputs]] #2: status %IW2 overlaps status %IW2 of [[analog_inputs]] #1, "
     "which already carries 'f'"),
    (('address = "%IW4"', 'address = "%IW2"'),
     "[[analog_inputs]] #2: %IW2 overlaps status %IW2 of [[analog_inputs]] #1"),
    (('status = "%IW2"', 'status = "%IW4"'),
     "[[analog_inputs]] #2: %IW4 overlaps status %IW4 of [[analog_inputs]] #1"),
    (('status = "%IW2"', 'status = "%IW1"'),
     "[[analog_inputs]] #1: %IW0 (signal 'f'): status %IW1 overlaps the value's address %IW0"),
    (('status = "%IW2"', 'status = "%ID2"'),
     "[[analog_inputs]] #1: %IW0 (signal 'f'): status must be an %IW address"),
    (('status = "%IW2"', 'status = "%IW99998"'), "[[analog_inputs]] #1: %IW99998"),
    (('format = "siemens"', 'format = "siemens"\nraw = [0, 32767]'),
     "the Siemens format's raw range is 0..27648"),
    (('raw = [0, 32767]\n', ''), "[[analog_inputs]] #2: %IW4 (signal 'f'): the linear "
                                 "format needs the raw range"),
])
def test_card_mistakes_in_the_project_are_located(project: Path, capsys, edit, message):
    toml = project / "stplc.toml"
    toml.write_text(toml.read_text().replace(*edit), encoding="utf-8")
    assert main(["run", str(project), "--duration", "100ms"]) == 1
    err = capsys.readouterr().err
    assert f"{toml}: error: " in err and message in err, err
    assert "Traceback" not in err


@pytest.mark.parametrize("fault, message", [
    ('{ "%QX8.0" = { wire_break = true } }', "channel %QX8.0: wire_break is for an analog input"),
    ('{ "%QX8.0" = { card_fault = false } }', "channel %QX8.0: card_fault is for an analog input"),
    ('{ "%IW0" = { wire_break = "yes" } }', "wire_break is true (the fault) or false"),
    ('{ "%IW0" = { card_fault = 1 } }', "card_fault is true (the fault) or false"),
    ('{ "%IW2" = { wire_break = true } }', "no channel at %IW2"),
])
def test_fault_mistakes_in_a_scenario_are_located(project: Path, fault, message):
    path = channel_fault_scenario(project / "bad.toml", fault)
    with pytest.raises(ScenarioError) as caught:
        prepare_scenario(path, project_dir=project)
    assert f"{path}: error: [[action]] #1" in str(caught.value)
    assert message in str(caught.value), str(caught.value)
