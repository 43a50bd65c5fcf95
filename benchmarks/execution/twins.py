"""Hand-written Python twins of the execution benchmark's ST programs.

Each class does, in `scan()`, the computation of one PROGRAM Main of this folder as an
engineer would write it directly in Python, with the IEC semantics the engine promises
(st_runtime/runtime/values.py), so that both give identical results scan after scan:

- REAL: every operation's result is rounded to IEEE single precision (`f32`,
  struct-based, overflow to +-inf), as the PLC's FPU rounds each single-precision
  instruction and the engine does; negation and ABS are exact and need none.
- Integers: every store that can overflow wraps to its type in two's complement; stores
  that cannot (a loop counter, a FIND result, a sum of small positives checked against
  the limit) use the cheapest exact form. DINT division truncates toward zero and MOD takes
  the sign of the dividend.
- STRING[80]: every store keeps at most 80 characters.
- Standard FBs (R_TRIG, CTU, TON) are small classes with the IEC behaviour; TIME is in
  milliseconds and the clock starts at 0 and advances one interval per scan, read at the
  start of the scan.

They are fair twins: plain idiomatic Python (locals in hot loops, `for ... in range`,
0-based lists), neither copies of the generated code nor deliberately slow. Array indices
are not checked: every index below comes from a FOR loop whose bounds keep it inside the
array, so a check could never fire. Each `state()` returns the values the benchmark
compares with the compiled program's.
"""

from __future__ import annotations

import math
import struct

_F32 = struct.Struct("<f")
_pack = _F32.pack
_unpack = _F32.unpack

DINT_MAX = 0x7FFF_FFFF
INT_MAX = 0x7FFF
TWO32 = 0x1_0000_0000
HALF32 = 0x8000_0000
MASK32 = 0xFFFF_FFFF


def f32(x: float) -> float:
    """`x` rounded to single precision (a REAL operation's result, or a store); overflow
    gives +-inf."""
    try:
        return _unpack(_pack(x))[0]
    except OverflowError:
        return math.copysign(math.inf, x)


def wrap32(v: int) -> int:
    """`v` wrapped to DINT."""
    return ((v + HALF32) & MASK32) - HALF32


def imod(a: int, b: int) -> int:
    """IEC MOD: the remainder has the sign of the dividend."""
    r = a % b
    if r and (a < 0) != (b < 0):
        r -= b
    return r


def fdiv(a: float, b: float) -> float:
    """REAL division by zero as the FPU does it (the non-zero case is inlined by callers)."""
    if b:
        return a / b
    if a == 0 or a != a:
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


# ---------------------------------------------------------------------- pi_loop.st


class PiController:
    """FB_PI: PI regulator, integrator clamped to [out_min, out_max], output limited."""

    __slots__ = ("kp", "ki", "ts", "out_min", "out_max", "error", "integrator", "raw",
                 "out", "saturated")

    def __init__(self) -> None:
        self.kp = f32(1.5)
        self.ki = f32(4.0)
        self.ts = f32(0.01)
        self.out_min = f32(-40.0)
        self.out_max = f32(40.0)
        self.error = 0.0
        self.integrator = 0.0
        self.raw = 0.0
        self.out = 0.0
        self.saturated = False

    def step(self, setpoint: float, actual: float) -> float:
        """One controller step; returns the output."""
        out_max = self.out_max
        out_min = self.out_min
        error = f32(setpoint - actual)
        integrator = f32(self.integrator + f32(f32(self.ki * self.ts) * error))
        if integrator > out_max:
            integrator = out_max
        elif integrator < out_min:
            integrator = out_min
        raw = f32(f32(self.kp * error) + integrator)
        if raw > out_max:
            out = out_max
            self.saturated = True
        elif raw < out_min:
            out = out_min
            self.saturated = True
        else:
            out = raw
            self.saturated = False
        self.error = error
        self.integrator = integrator
        self.raw = raw
        self.out = out
        return out


SP_HIGH = f32(63.7)
SP_LOW = f32(-21.3)


class PiLoop:
    """pi_loop.st: the PI regulator closing the loop around a first-order plant."""

    def __init__(self, interval_ms: int = 10) -> None:
        self.pi = PiController()
        self.y = 0.0
        self.u = 0.0
        self.sp = 0.0
        self.gain = f32(2.5)
        self.tau = f32(0.35)
        self.ts = f32(0.01)
        self.scan_no = 0
        self.sat_steps = 0
        self.sum_abs_e = 0.0

    def scan(self) -> None:
        scan_no = self.scan_no + 1
        if scan_no > DINT_MAX:
            scan_no -= TWO32
        self.scan_no = scan_no
        sp = SP_HIGH if imod(scan_no, 20) < 10 else SP_LOW
        pi = self.pi
        pi.ts = ts = self.ts
        step = pi.step
        tau = self.tau
        gain = self.gain
        y = self.y
        u = self.u
        sat_steps = self.sat_steps
        sum_abs_e = 0.0
        for _ in range(200):
            u = step(sp, y)
            y = f32(y + f32(f32(ts / tau if tau else fdiv(ts, tau)) * f32(f32(gain * u) - y)))
            sum_abs_e = f32(sum_abs_e + abs(f32(sp - y)))
            if pi.saturated:
                sat_steps += 1
                if sat_steps > DINT_MAX:
                    sat_steps -= TWO32
        self.sp = sp
        self.y = y
        self.u = u
        self.sat_steps = sat_steps
        self.sum_abs_e = sum_abs_e

    def state(self) -> dict:
        pi = self.pi
        return {"Y": self.y, "U": self.u, "Sp": self.sp, "Scan": self.scan_no,
                "SatSteps": self.sat_steps, "SumAbsE": self.sum_abs_e,
                "Pi.Integrator": pi.integrator, "Pi.Out": pi.out,
                "Pi.Saturated": pi.saturated, "Pi.Error": pi.error}


# ------------------------------------------------------------------------- sort.st


class Sort:
    """sort.st: LCG fill of 64 DINTs (wrapping), bubble sort, wrapping checksum."""

    def __init__(self, interval_ms: int = 10) -> None:
        self.data = [0] * 64
        self.seed = 20240611
        self.checksum = 0
        self.swaps = 0
        self.scan_no = 0

    def scan(self) -> None:
        scan_no = self.scan_no + 1
        if scan_no > DINT_MAX:
            scan_no -= TWO32
        self.scan_no = scan_no
        data = self.data
        seed = self.seed
        for i in range(64):
            seed = ((seed * 1103515245 + 12345 + HALF32) & MASK32) - HALF32
            # DINT '/' truncates toward zero, MOD keeps the sign of the dividend
            q = seed // 65536 if seed >= 0 else -(-seed // 65536)
            data[i] = q % 100000 if q >= 0 else -(-q % 100000)
        self.seed = seed
        swaps = self.swaps
        for i in range(1, 64):
            for j in range(64 - i):
                a = data[j]
                b = data[j + 1]
                if a > b:
                    data[j] = b
                    data[j + 1] = a
                    swaps += 1
                    if swaps > DINT_MAX:
                        swaps -= TWO32
        self.swaps = swaps
        checksum = self.checksum
        for v in data:
            checksum = ((checksum * 31 + v + HALF32) & MASK32) - HALF32
        self.checksum = checksum

    def state(self) -> dict:
        return {"Data": list(self.data), "Seed": self.seed, "Checksum": self.checksum,
                "Swaps": self.swaps, "Scan": self.scan_no}


# --------------------------------------------------------------------- fb_heavy.st


class RTrig:
    """R_TRIG: Q is TRUE in the call where CLK is TRUE after being FALSE."""

    __slots__ = ("q", "m")

    def __init__(self) -> None:
        self.q = False
        self.m = False

    def step(self, clk: bool) -> bool:
        self.q = q = clk and not self.m
        self.m = clk
        return q


class Ctu:
    """CTU (INT): R resets CV, a rising CU counts up to 32767; Q := CV >= PV."""

    __slots__ = ("cv", "q", "cu_m")

    def __init__(self) -> None:
        self.cv = 0
        self.q = False
        self.cu_m = False

    def step(self, cu: bool, r: bool, pv: int) -> bool:
        if r:
            self.cv = 0
        elif cu and not self.cu_m and self.cv < INT_MAX:
            self.cv += 1
        self.cu_m = cu
        self.q = q = self.cv >= pv
        return q


class Ton:
    """TON (TIME in ms): Q once IN has been TRUE for PT; ET := MIN(now - start, PT)."""

    __slots__ = ("q", "et", "in_m", "start")

    def __init__(self) -> None:
        self.q = False
        self.et = 0
        self.in_m = False
        self.start = 0

    def step(self, in_: bool, pt: int, now: int) -> bool:
        if pt < 0:
            pt = 0
        if in_:
            if not self.in_m:
                self.start = now
            et = now - self.start
            if et > pt:
                et = pt
            elif et < 0:
                et = 0
            self.et = et
            self.q = q = et >= pt
        else:
            self.q = q = False
            self.et = 0
        self.in_m = in_
        return q


IDLE, FILLING, HEATING, DRAINING, FAULT = range(5)


class Station:
    """FB_Station: start edge, CASE state machine, heating timer, batch counter."""

    __slots__ = ("heat_time", "max_batches", "state", "batches", "valve", "heater",
                 "start_edge", "done", "heat_timer", "steps")

    def __init__(self) -> None:
        self.heat_time = 40
        self.max_batches = 6
        self.state = IDLE
        self.batches = 0
        self.valve = False
        self.heater = False
        self.start_edge = RTrig()
        self.done = Ctu()
        self.heat_timer = Ton()
        self.steps = 0

    def step(self, start: bool, level: bool, reset: bool, now: int) -> None:
        started = self.start_edge.step(start)
        state = self.state
        if state == IDLE:
            self.valve = False
            self.heater = False
            if started:
                state = FILLING
        elif state == FILLING:
            self.valve = True
            if level:
                state = HEATING
        elif state == HEATING:
            self.valve = False
            self.heater = True
            if self.heat_timer.q:
                state = DRAINING
        elif state == DRAINING:
            self.heater = False
            if not level:
                state = IDLE
        elif state == FAULT:
            self.valve = False
            self.heater = False
            if reset:
                state = IDLE
        self.heat_timer.step(state == HEATING, self.heat_time, now)
        done = self.done
        full = done.step(state == DRAINING, reset, self.max_batches)
        self.batches = done.cv
        if full and state == IDLE:
            state = FAULT
        self.state = state
        steps = self.steps + 1
        if steps > DINT_MAX:
            steps -= TWO32
        self.steps = steps


class FbHeavy:
    """fb_heavy.st: 50 stations driven by patterns of the scan counter."""

    def __init__(self, interval_ms: int = 10) -> None:
        self.stations = [Station() for _ in range(50)]
        self.scan_no = 0
        self.n_heating = 0
        self.n_faults = 0
        self.n_valves = 0
        self.total = 0
        self.interval_ms = interval_ms
        self.now = 0            # TIME of the scan start, in ms

    def scan(self) -> None:
        scan_no = self.scan_no + 1
        if scan_no > DINT_MAX:
            scan_no -= TWO32
        self.scan_no = scan_no
        now = self.now
        n_heating = n_faults = n_valves = 0
        total = self.total
        k = 0
        for station in self.stations:
            k += 1
            a = scan_no + k                  # DINT sums of a DINT and small positives
            if a > DINT_MAX:
                a -= TWO32
            b = scan_no + 3 * k
            if b > DINT_MAX:
                b -= TWO32
            station.step((a % 7 if a >= 0 else imod(a, 7)) == 0,
                         (b % 11 if b >= 0 else imod(b, 11)) > 4,
                         (a % 97 if a >= 0 else imod(a, 97)) == 0,
                         now)
            state = station.state
            if state == HEATING:
                n_heating += 1
            elif state == FAULT:
                n_faults += 1
            if station.valve:
                n_valves += 1
            total += station.batches         # CV of a CTU: 0..32767
            if total > DINT_MAX:
                total -= TWO32
        self.n_heating = n_heating          # at most 50: INT cannot overflow
        self.n_faults = n_faults
        self.n_valves = n_valves
        self.total = total
        self.now = now + self.interval_ms

    def state(self) -> dict:
        out = {"Scan": self.scan_no, "NHeating": self.n_heating, "NFaults": self.n_faults,
               "NValves": self.n_valves, "Total": self.total}
        out["Stations"] = [
            (s.state, s.batches, s.valve, s.heater, s.steps, s.start_edge.q,
             s.done.cv, s.done.q, s.heat_timer.q, s.heat_timer.et)
            for s in self.stations]
        return out


# ---------------------------------------------------------------------- strings.st


class Strings:
    """strings.st: 20 messages per scan from CONCAT, *_TO_STRING, LEFT, MID, FIND, LEN."""

    def __init__(self, interval_ms: int = 10) -> None:
        self.msg = [""] * 20
        self.line = ""
        self.field = ""
        self.tag = ""
        self.scan_no = 0
        self.pos = 0
        self.total_len = 0
        self.pos_sum = 0

    def scan(self) -> None:
        scan_no = self.scan_no + 1
        if scan_no > DINT_MAX:
            scan_no -= TWO32
        self.scan_no = scan_no
        msg = self.msg
        total_len = self.total_len
        pos_sum = self.pos_sum
        line = field = tag = ""
        pos = 0
        for k in range(1, 21):
            line = ("Station " + str(k))[:80]
            line = (line + " value=")[:80]
            line = (line + str(wrap32(scan_no * k - 500)))[:80]
            line = (line + ";unit=mm")[:80]
            pos = line.find("=") + 1                     # FIND: 1-based, 0 if absent
            length = line.find(";") + 1 - pos - 1
            field = line[pos:pos + length] if length > 0 else ""   # MID(line, L, pos + 1)
            tag = line[:7]                               # LEFT(line, 7)
            m = (tag + "#" + field + " | " + line)[:80]
            if len(m) > 44:
                m = (m + m)[:80]
            msg[k - 1] = m
            total_len += len(m)                          # LEN: at most 80
            if total_len > DINT_MAX:
                total_len -= TWO32
            pos_sum += pos
            if pos_sum > DINT_MAX:
                pos_sum -= TWO32
        self.line = line
        self.field = field
        self.tag = tag
        self.pos = pos
        self.total_len = total_len
        self.pos_sum = pos_sum

    def state(self) -> dict:
        return {"Msg": list(self.msg), "Line": self.line, "Field": self.field,
                "Tag": self.tag, "Scan": self.scan_no, "Pos": self.pos,
                "TotalLen": self.total_len, "PosSum": self.pos_sum}
