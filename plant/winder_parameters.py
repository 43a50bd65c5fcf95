"""The winder's parameter set: every physical symbol of the paper's nomenclature (SI),
the model options (brake model, web model, radius build-down, the windup's holding
brake), their validation, and
reading them from a TOML file (`winder_params.toml`, the documented set). `plant.winder`
holds the equations that use them and re-exports these names."""

from __future__ import annotations

import math
import tomllib
from collections.abc import Mapping
from dataclasses import MISSING, dataclass, fields
from pathlib import Path

DEFAULT_PARAMS_PATH = Path(__file__).with_name("winder_params.toml")
"""The documented parameter set shipped with the package."""

BRAKE_MODELS = ("motor", "friction")
"""The unwind brake models: the paper's motor-like torque K_TB·p, or friction."""

WEB_MODELS = ("elastic", "slack")
"""The web span models: the paper's elastic law (10), or a web that goes slack."""

ROLL_GEOMETRY = ("h", "rho", "width", "R_core")
"""The parameters that `build_down` needs (J_core may be derived from J1)."""

J1_TOLERANCE = 0.01
"""How closely an explicit J_core must reproduce J1 at R1 (relative): one parameter set
never holds two different inertias of the same roll."""


@dataclass(frozen=True)
class WinderParams:
    """The winder's parameters: every physical symbol of the paper's nomenclature, in SI.

    The nomenclature's other symbols are not plant parameters: p, v_j, t_j, n are states,
    V and v2ref inputs, t_jref belongs to the tension regulator, and N, Δt and T_s to the
    task configuration. `v2_max` (the top speed) is added because the span time constant
    L/v2 and hence the integration step are judged at top speed.
    """

    tau_EP: float   # s         E/P + airbag time constant τ_E/P
    K_EP: float     # Pa/V      E/P gain K_E/P
    K_TB: float     # N·m/Pa    unwind brake torque constant
    R1: float       # m         unwind (parent roll) radius, operating point
    J1: float       # kg·m²     unwind inertia, operating point
    B1: float       # N·m·s/rad unwind viscous damping
    E: float        # Pa        elastic modulus of the web (machine direction)
    A: float        # m²        cross-sectional area of the web (width × caliper)
    L: float        # m         web span length, unwind to windup
    R2: float       # m         windup radius (equivalent roll)
    J2: float       # kg·m²     windup inertia (equivalent roll)
    B2: float       # N·m·s/rad windup viscous damping
    K_TM: float     # N·m/A     windup motor torque constant
    K_P: float      # A·s/m     windup speed regulator proportional gain
    K_I: float      # A/m       windup speed regulator integral gain
    v2_max: float   # m/s       top winder speed
    t0: float = 0.0  # N        tension of the web entering the span (wound-in tension)
    # The paper's future work; the defaults keep its model (see the module docstring).
    brake_model: str = "motor"   # "motor" (paper: K_TB·p) or "friction" (opposes motion)
    web_model: str = "elastic"   # "elastic" (paper: (10), also in compression) or "slack"
    build_down: bool = False     # R1 a state, J1 = J1(R1); R1, J1 above are the start
    h: float | None = None       # m         web thickness (caliper)
    rho: float | None = None     # kg/m³     paper density in the roll
    width: float | None = None   # m         web (roll) width
    R_core: float | None = None  # m         spool (core) radius: the empty roll
    J_core: float | None = None  # kg·m²     spool inertia; None: J1 − J_paper(R1)
    static_ratio: float = 1.0    # 1         static / kinetic brake friction, ≥ 1
    # The windup drive's motor holding brake (not the paper's; off keeps its model).
    windup_brake: bool = False   # the input brake2 closes a holding brake on the windup
    T2_hold: float | None = None  # N·m     its torque, static and kinetic (at the drum)

    def __post_init__(self) -> None:
        # The gains K_EP, K_TB, K_TM may be 0 (a fault a scenario injects: an E/P without
        # supply); the project's own set then has no operating point (steady_state).
        positive = ("tau_EP", "R1", "J1", "E", "A", "L", "R2", "J2", "v2_max")
        for name in PAPER_NUMBERS:
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"winder parameter {name} must be a finite number, "
                                 f"got {getattr(self, name)!r}")
        for name in positive:
            if not getattr(self, name) > 0.0:
                raise ValueError(f"winder parameter {name} must be positive, "
                                 f"got {getattr(self, name)!r}")
        for name in PAPER_NUMBERS:
            if name not in positive and not getattr(self, name) >= 0.0:
                raise ValueError(f"winder parameter {name} must not be negative, "
                                 f"got {getattr(self, name)!r}")
        if not self.t0 < self.EA:
            raise ValueError(f"winder parameter t0 = {self.t0} N must be below EA = {self.EA} N")
        self._check_future_work()

    def _check_future_work(self) -> None:
        """Validate the build-down, friction-brake, slack-web and windup-brake options."""
        for name, models in (("brake_model", BRAKE_MODELS), ("web_model", WEB_MODELS)):
            if getattr(self, name) not in models:
                raise ValueError(f"winder parameter {name} must be one of "
                                 f"{', '.join(map(repr, models))}, got {getattr(self, name)!r}")
        if not isinstance(self.build_down, bool):
            raise ValueError(f"winder parameter build_down must be true or false, "
                             f"got {self.build_down!r}")
        if not (self.static_ratio >= 1.0 and math.isfinite(self.static_ratio)):
            raise ValueError(f"winder parameter static_ratio must be at least 1, "
                             f"got {self.static_ratio!r}")
        self._check_windup_brake()
        for name in ROLL_GEOMETRY + ("J_core",):
            value = getattr(self, name)
            if value is not None and not (value > 0.0 and math.isfinite(value)):
                raise ValueError(f"winder parameter {name} must be positive, got {value!r}")
        if not self.build_down:
            return
        missing = [name for name in ROLL_GEOMETRY if getattr(self, name) is None]
        if missing:
            raise ValueError(f"build_down needs winder parameter(s) "
                             f"{', '.join(map(repr, missing))}")
        if not self.R_core < self.R1:
            raise ValueError(f"winder parameter R_core = {self.R_core} m must be below "
                             f"R1 = {self.R1} m")
        paper = self.paper_inertia(self.R1)
        if self.J_core is None:
            if not self.J1 > paper:
                raise ValueError(f"J1 = {self.J1} kg·m² is below the inertia of the paper "
                                 f"alone at R1 = {self.R1} m ({paper:.6g} kg·m²): "
                                 f"check rho, width, R_core")
        elif abs(self.J_core + paper - self.J1) > J1_TOLERANCE * self.J1:
            raise ValueError(f"J_core = {self.J_core} kg·m² gives J1(R1 = {self.R1} m) = "
                             f"{self.J_core + paper:.6g} kg·m², but J1 = {self.J1} kg·m²")

    def _check_windup_brake(self) -> None:
        """Validate windup_brake and its holding torque T2_hold."""
        if not isinstance(self.windup_brake, bool):
            raise ValueError(f"winder parameter windup_brake must be true or false, "
                             f"got {self.windup_brake!r}")
        hold = self.T2_hold
        # 0 N·m is allowed: a worn-out brake, a fault a scenario may inject.
        if hold is not None and not (hold >= 0.0 and math.isfinite(hold)):
            raise ValueError(f"winder parameter T2_hold must be a torque >= 0 N·m, "
                             f"got {hold!r}")
        if self.windup_brake and hold is None:
            raise ValueError("windup_brake needs winder parameter 'T2_hold' (N·m, the "
                             "holding brake's torque at the windup drum)")

    @property
    def EA(self) -> float:
        """Web tensile stiffness E·A (N)."""
        return self.E * self.A

    @property
    def paper_model(self) -> bool:
        """True when every option is the paper's: motor brake, elastic web, constant R1,
        no windup holding brake."""
        return (self.brake_model == "motor" and self.web_model == "elastic"
                and not self.build_down and not self.windup_brake)

    def paper_inertia(self, R1: float) -> float:
        """(π/2)·ρ·w·(R1⁴ − R_core⁴): the inertia (kg·m²) of the paper wound on the spool."""
        return 0.5 * math.pi * self.rho * self.width * (R1 ** 4 - self.R_core ** 4)

    @property
    def spool_inertia(self) -> float:
        """J_core (kg·m²), or if not given the J1 at R1 less the paper's inertia there."""
        if self.J_core is not None:
            return self.J_core
        return self.J1 - self.paper_inertia(self.R1)


_FIELD_NAMES = tuple(f.name for f in fields(WinderParams))
PAPER_NUMBERS = _FIELD_NAMES[:_FIELD_NAMES.index("t0") + 1]
"""The numeric parameters of the paper's model, tau_EP … t0, in declaration order."""

FIELD_KINDS = {"brake_model": str, "web_model": str, "build_down": bool,
               "windup_brake": bool}
"""The parameters that are not numbers, and their TOML type; every other one is a number."""


def params_from_mapping(data: Mapping[str, object], source: str = "winder parameters"
                        ) -> WinderParams:
    """WinderParams from a flat mapping of symbol → value.

    Every value is a number except brake_model ("motor" or "friction"), web_model
    ("elastic" or "slack"), build_down and windup_brake (booleans). Raises ValueError
    naming the key for an unknown key or a value of the wrong type, and naming every
    missing key (t0 and the options may be left out; they default to the paper's model).
    Invalid combinations (build_down without the roll geometry, windup_brake without
    T2_hold, static_ratio below 1, ...) raise ValueError too.
    """
    known = {f.name: f for f in fields(WinderParams)}
    values = {}
    for key, value in data.items():
        if key not in known:
            raise ValueError(f"{source}: unknown winder parameter {key!r} "
                             f"(expected: {', '.join(known)})")
        kind = FIELD_KINDS.get(key, float)
        if kind is float:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f"{source}: winder parameter {key!r} must be a number, "
                                 f"got {value!r}")
            value = float(value)
        elif not isinstance(value, kind):
            what = "a string" if kind is str else "true or false"
            raise ValueError(f"{source}: winder parameter {key!r} must be {what}, "
                             f"got {value!r}")
        values[key] = value
    required = [name for name, f in known.items() if f.default is MISSING]
    missing = [name for name in required if name not in data]
    if missing:
        raise ValueError(f"{source}: missing winder parameter(s) {', '.join(map(repr, missing))}")
    try:
        return WinderParams(**values)
    except ValueError as error:
        raise ValueError(f"{source}: {error}") from None


def params_mapping(params: WinderParams) -> dict[str, object]:
    """The parameter set as the flat mapping `params_from_mapping` reads (options left
    unset are left out)."""
    return {f.name: getattr(params, f.name) for f in fields(WinderParams)
            if getattr(params, f.name) is not None}


def load_params(path: str | Path = DEFAULT_PARAMS_PATH) -> WinderParams:
    """Read a winder parameter set from a TOML file of top-level `symbol = number` lines."""
    path = Path(path)
    with path.open("rb") as fh:
        data = tomllib.load(fh)
    return params_from_mapping(data, source=str(path))
