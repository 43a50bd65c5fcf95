"""Build the tank FMU of the FMU tests from its C source: a real FMU, compiled with the
system's C compiler against the FMI headers fmpy ships, zipped with its model description.

    python tests/fmu/build.py tank.fmu                 # FMI 2.0, model exchange + co-simulation
    python tests/fmu/build.py tank3.fmu --fmi 3 --kinds cs

The model (tank_model.h) is the tank of tests/equations_plant: a level h filled by a pump
and drained through an outlet, with an alarm `high` that changes at events. fmi2_tank.c
and fmi3_tank.c put it behind the FMI 2.0 and 3.0 interfaces, both kinds in one binary;
the model description, written here from one table of variables, says which kinds the
FMU offers and whether it gives directional derivatives. `platform` puts the binary in
another platform's folder (an FMU this machine cannot run), and `truncated_fmu`,
`corrupted_fmu` and `fmi1_fmu` write the archives of the error tests.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Optional
from xml.sax.saxutils import quoteattr

HERE = Path(__file__).resolve().parent
MODEL = "tank"
TOKEN = "{8c4e810f-3df3-4a00-8276-176fa3c9b7a1}"      # TANK_TOKEN of tank_model.h
INTERNAL_STEP = 1e-3                                  # TANK_INTERNAL_STEP of tank_model.h


@dataclass(frozen=True)
class Variable:
    """One variable of the model description (value references as tank_model.h's)."""
    name: str
    vr: int
    causality: str
    variability: str
    initial: Optional[str] = None
    start: Optional[float] = None
    unit: Optional[str] = None
    low: Optional[float] = None
    high: Optional[float] = None
    boolean: bool = False
    derivative_of: Optional[str] = None
    description: str = ""


VARIABLES = (
    Variable("h", 1, "output", "continuous", "calculated", unit="m", low=0.0, high=2.0,
             description="the level"),
    Variable("der(h)", 2, "local", "continuous", "calculated", unit="m/s", derivative_of="h"),
    Variable("pump", 3, "input", "continuous", start=0.0, unit="1", low=0.0, high=1.0,
             description="the pump's command, 0 (off) to 1 (full flow)"),
    Variable("q_out", 4, "output", "continuous", "calculated", unit="m3/s",
             description="the outlet's flow"),
    Variable("q_in", 5, "output", "continuous", "calculated", unit="m3/s",
             description="the pump's flow"),
    Variable("area", 6, "parameter", "fixed", "exact", 1.0, "m2", low=1e-6),
    Variable("k", 7, "parameter", "tunable", "exact", 0.01, "m2.5/s", low=0.0,
             description="the outlet's coefficient"),
    Variable("q_pump", 8, "parameter", "tunable", "exact", 0.02, "m3/s", low=0.0),
    Variable("h0", 9, "parameter", "fixed", "exact", 0.5, "m", low=0.0, high=2.0,
             description="the level at time zero"),
    Variable("h_high", 10, "parameter", "tunable", "exact", 1.8, "m", low=0.0,
             description="the level above which `high` is set"),
    Variable("h_max", 11, "parameter", "fixed", "exact", 2.0, "m", low=0.0,
             description="the rim: a level above it is an error of the model"),
    Variable("high", 12, "output", "discrete", "calculated", boolean=True,
             description="the high-level alarm"),
    Variable("z", 13, "local", "continuous", "calculated", unit="m",
             description="the event indicator h - h_high"),
)
TIME = Variable("time", 0, "independent", "continuous", unit="s")


def find_compiler() -> Optional[str]:
    """The C compiler to use: $CC, else `cc` or `gcc` on the PATH; None without one."""
    for name in (os.environ.get("CC"), "cc", "gcc"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def fmi_headers() -> Path:
    """The folder of the FMI 2.0 and 3.0 headers inside the installed fmpy."""
    import fmpy

    return Path(fmpy.__file__).resolve().parent / "c-code"


def compile_binary(fmi_version: int, folder: Path) -> Path:
    """Compile the tank for FMI `fmi_version` (2 or 3) into `folder`/tank.so (once: an
    existing binary is reused). RuntimeError with the compiler's output if it fails."""
    target = folder / f"fmi{fmi_version}" / f"{MODEL}.so"
    if target.is_file():
        return target
    compiler = find_compiler()
    if compiler is None:
        raise RuntimeError("no C compiler (set CC, or install cc/gcc)")
    target.parent.mkdir(parents=True, exist_ok=True)
    command = [compiler, "-shared", "-fPIC", "-O2", "-std=c99", "-Wall", "-Wextra",
               f"-I{fmi_headers()}", f"-I{HERE}", "-o", str(target),
               str(HERE / f"fmi{fmi_version}_tank.c"), "-lm"]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed:\n{done.stdout}{done.stderr}")
    return target


def model_description(fmi_version: int, kinds: tuple[str, ...] = ("me", "cs"),
                      directional_derivatives: bool = True) -> str:
    """The modelDescription.xml of the tank for FMI `fmi_version`, offering the `kinds`
    ("me" model exchange, "cs" co-simulation)."""
    if fmi_version == 2:
        return _fmi2_description(kinds, directional_derivatives)
    if fmi_version == 3:
        return _fmi3_description(kinds, directional_derivatives)
    raise ValueError(f"FMI version {fmi_version}: the tank is built for 2 or 3")


def build_fmu(path: Path, fmi_version: int = 2, kinds: tuple[str, ...] = ("me", "cs"),
              directional_derivatives: bool = True, platform: Optional[str] = None,
              build_folder: Optional[Path] = None) -> Path:
    """Compile (into `build_folder`, default beside `path`) and zip the tank FMU at
    `path`. `platform` names the binaries/ folder (default this machine's: linux64 for
    FMI 2.0, x86_64-linux for FMI 3.0); another platform's gets a `.dll` name."""
    path = Path(path)
    binary = compile_binary(fmi_version, Path(build_folder or path.parent / "build"))
    native = "linux64" if fmi_version == 2 else "x86_64-linux"
    folder = platform or native
    suffix = ".so" if folder == native else ".dll"
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("modelDescription.xml",
                         model_description(fmi_version, kinds, directional_derivatives))
        archive.write(binary, f"binaries/{folder}/{MODEL}{suffix}")
        for source in ("tank_model.h", f"fmi{fmi_version}_tank.c"):
            archive.write(HERE / source, f"sources/{source}")
    return path


def truncated_fmu(path: Path, good: Path) -> Path:
    """A truncated copy of the FMU `good` at `path`: a zip whose directory is missing
    (a download cut short)."""
    data = Path(good).read_bytes()
    Path(path).write_bytes(data[: len(data) // 2])
    return Path(path)


def corrupted_fmu(path: Path, good: Path) -> Path:
    """A copy of the FMU `good` at `path` with bytes of its binary's compressed data
    overwritten: the zip's directory is whole, the member fails to decompress or its
    checksum."""
    data = bytearray(Path(good).read_bytes())
    with zipfile.ZipFile(good) as archive:
        member = next(i for i in archive.infolist() if i.filename.startswith("binaries/"))
    # The member's data follows its 30-byte local header, its name and its extra field.
    name_length = int.from_bytes(data[member.header_offset + 26:member.header_offset + 28],
                                 "little")
    extra_length = int.from_bytes(data[member.header_offset + 28:member.header_offset + 30],
                                  "little")
    start = member.header_offset + 30 + name_length + extra_length
    middle = start + member.compress_size // 2
    data[middle:middle + 64] = bytes(64)
    Path(path).write_bytes(bytes(data))
    return Path(path)


def fmi1_fmu(path: Path) -> Path:
    """An archive whose model description says FMI 1.0 (no binary: it is refused first)."""
    with zipfile.ZipFile(path, "w") as archive:
        archive.writestr("modelDescription.xml",
                         f'<?xml version="1.0" encoding="UTF-8"?>\n<fmiModelDescription '
                         f'fmiVersion="1.0" modelName="{MODEL}" modelIdentifier="{MODEL}" '
                         f'guid="{TOKEN}" numberOfContinuousStates="1" '
                         f'numberOfEventIndicators="0">\n<ModelVariables/>\n'
                         f'</fmiModelDescription>\n')
    return Path(path)


# --------------------------------------------------------------------------- XML

def _attributes(**values) -> str:
    return "".join(f" {name}={quoteattr(_text(value))}" for name, value in values.items()
                   if value is not None)


def _text(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, float) else str(value)


def _units() -> str:
    units = sorted({v.unit for v in (TIME, *VARIABLES) if v.unit})
    return "  <UnitDefinitions>\n" + "".join(f'    <Unit name="{u}"/>\n' for u in units) + \
        "  </UnitDefinitions>\n"


def _fmi2_description(kinds: tuple[str, ...], directional: bool) -> str:
    index = {v.name: i + 1 for i, v in enumerate(VARIABLES)}
    head = ('<?xml version="1.0" encoding="UTF-8"?>\n<fmiModelDescription'
            + _attributes(fmiVersion="2.0", modelName=MODEL, guid=TOKEN,
                          description="a gravity-drained tank with a pump (stplc's tests)",
                          generationTool="stplc tests/fmu/build.py",
                          numberOfEventIndicators=1) + ">\n")
    if "me" in kinds:
        head += f"  <ModelExchange{_attributes(modelIdentifier=MODEL, providesDirectionalDerivative=directional)}/>\n"
    if "cs" in kinds:
        head += ("  <CoSimulation" + _attributes(
            modelIdentifier=MODEL, canHandleVariableCommunicationStepSize=True,
            providesDirectionalDerivative=directional) + "/>\n")
    body = _units() + '  <DefaultExperiment startTime="0.0" stopTime="100.0"/>\n'
    body += "  <ModelVariables>\n"
    for v in VARIABLES:
        body += ("    <ScalarVariable" + _attributes(
            name=v.name, valueReference=v.vr, description=v.description or None,
            causality=v.causality, variability=v.variability, initial=v.initial) + ">\n")
        if v.boolean:
            body += "      <Boolean/>\n"
        else:
            body += ("      <Real" + _attributes(
                derivative=index[v.derivative_of] if v.derivative_of else None,
                unit=v.unit, min=v.low, max=v.high, start=v.start) + "/>\n")
        body += "    </ScalarVariable>\n"
    body += "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n"
    outputs = [v for v in VARIABLES if v.causality == "output"]
    body += "".join(f'      <Unknown index="{index[v.name]}"/>\n' for v in outputs)
    body += "    </Outputs>\n    <Derivatives>\n"
    derivatives = [v for v in VARIABLES if v.derivative_of]
    body += "".join(f'      <Unknown index="{index[v.name]}"/>\n' for v in derivatives)
    body += "    </Derivatives>\n    <InitialUnknowns>\n"
    initial = sorted({*outputs, *derivatives}, key=lambda v: index[v.name])
    body += "".join(f'      <Unknown index="{index[v.name]}"/>\n' for v in initial)
    body += "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n"
    return head + body


def _fmi3_description(kinds: tuple[str, ...], directional: bool) -> str:
    vrs = {v.name: v.vr for v in VARIABLES}
    head = ('<?xml version="1.0" encoding="UTF-8"?>\n<fmiModelDescription'
            + _attributes(fmiVersion="3.0", modelName=MODEL, instantiationToken=TOKEN,
                          description="a gravity-drained tank with a pump (stplc's tests)",
                          generationTool="stplc tests/fmu/build.py") + ">\n")
    if "me" in kinds:
        head += ("  <ModelExchange" + _attributes(
            modelIdentifier=MODEL, providesDirectionalDerivatives=directional,
            needsCompletedIntegratorStep=True) + "/>\n")
    if "cs" in kinds:
        head += ("  <CoSimulation" + _attributes(
            modelIdentifier=MODEL, canHandleVariableCommunicationStepSize=True,
            fixedInternalStepSize=INTERNAL_STEP, providesDirectionalDerivatives=directional)
            + "/>\n")
    body = _units() + '  <DefaultExperiment startTime="0.0" stopTime="100.0"/>\n'
    body += "  <ModelVariables>\n"
    for v in (TIME, *VARIABLES):
        element = "Boolean" if v.boolean else "Float64"
        body += (f"    <{element}" + _attributes(
            name=v.name, valueReference=v.vr, description=v.description or None,
            causality=v.causality, variability=v.variability, initial=v.initial,
            derivative=vrs[v.derivative_of] if v.derivative_of else None,
            unit=v.unit, min=v.low, max=v.high, start=v.start) + "/>\n")
    body += "  </ModelVariables>\n  <ModelStructure>\n"
    outputs = [v for v in VARIABLES if v.causality == "output"]
    derivatives = [v for v in VARIABLES if v.derivative_of]
    body += "".join(f'    <Output valueReference="{v.vr}"/>\n' for v in outputs)
    body += "".join(f'    <ContinuousStateDerivative valueReference="{v.vr}"/>\n'
                    for v in derivatives)
    initial = sorted({*outputs, *derivatives}, key=lambda v: v.vr)
    body += "".join(f'    <InitialUnknown valueReference="{v.vr}"/>\n' for v in initial)
    body += f'    <EventIndicator valueReference="{vrs["z"]}"/>\n'
    body += "  </ModelStructure>\n</fmiModelDescription>\n"
    return head + body


def main(argv: Optional[list[str]] = None) -> int:
    """`python tests/fmu/build.py PATH [--fmi 2|3] [--kinds me,cs]`."""
    parser = argparse.ArgumentParser(description="Build the tank FMU of stplc's tests.")
    parser.add_argument("path", type=Path, help="the .fmu to write")
    parser.add_argument("--fmi", type=int, choices=(2, 3), default=2)
    parser.add_argument("--kinds", default="me,cs",
                        help="me, cs or me,cs: the kinds the FMU offers (default both)")
    args = parser.parse_args(argv)
    kinds = tuple(k.strip() for k in args.kinds.split(",") if k.strip())
    if not kinds or set(kinds) - {"me", "cs"}:
        parser.error("--kinds takes me, cs or me,cs")
    try:
        with tempfile.TemporaryDirectory(prefix="stplc-fmu-build-") as build_folder:
            path = build_fmu(args.path, args.fmi, kinds, build_folder=Path(build_folder))
    except RuntimeError as exc:
        print(f"build.py: error: {exc}", file=sys.stderr)
        return 1
    names = {"me": "model exchange", "cs": "co-simulation"}
    print(f"wrote {path} (FMI {args.fmi}.0, {' and '.join(names[k] for k in kinds)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
