"""Interface models between the plant and the field side of the process image.

Plant signals are floats in SI engineering units; the image holds raw values. Each model
is a `Channel` (see channel.py for the calling protocol): `AnalogInput` (A/D: a
discrete-time sampler with range, resolution, clamping, noise and an input filter, in
the linear or the Siemens S7 value format, with an optional card status word:
card_formats.py),
`AnalogOutput` (D/A: a zero-order hold of the output image, with a fallback value while
the PLC is not running), `DigitalInput`,
`DigitalOutput`, `Encoder` (a wrapping counter sampled like an A/D), and `Delay` with
`DelayedInput`/`DelayedOutput` for a communications link (a pure delay), and
`LostOutput` for a failed output module (fault injection).
"""

from .adc import AnalogInput
from .channel import Channel
from .dac import AnalogOutput
from .delay import Delay, DelayedInput, DelayedOutput
from .digital import DigitalInput, DigitalOutput
from .encoder import Encoder
from .lost import LostOutput
from .scaling import LinearScale

__all__ = ["AnalogInput", "AnalogOutput", "Channel", "Delay", "DelayedInput",
           "DelayedOutput", "DigitalInput", "DigitalOutput", "Encoder", "LinearScale",
           "LostOutput"]
