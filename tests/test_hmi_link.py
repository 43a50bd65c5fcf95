"""The HMI link (st_runtime/hmi_link): the exchange's consistency and checks, then real
clients against real servers on loopback: an asyncua client browses, reads, writes a
setpoint and sees the plant respond; a pymodbus client reads the A/D's raw values and
writes a register the program reads; refused writes; clients that drop mid-session; the
command line's servers on ports the OS chose, and a hostile client's one line in the
run's output. Servers bind port 0 themselves; every wait is a condition with a deadline
(tests/test_hmi_hostile.py: malformed frames, wrong method calls, pipelining).
"""

from __future__ import annotations

import asyncio
import contextlib
import re
import signal
import socket
import struct
import subprocess
import sys
import threading
import time

import pytest

from st_runtime.hmi_link.exchange import Exchange, WriteRefused, convert, hmi_variables
from st_runtime.semantics import types as T

from conftest import DEADLINE_S, ROOT, wait_until

pytestmark = pytest.mark.hmi
asyncua = pytest.importorskip("asyncua")
pymodbus = pytest.importorskip("pymodbus")

WINDER = ROOT / "programs" / "winder"




def free_port() -> int:
    """A port free a moment ago, for the one test that needs two servers asked for the
    same port; every other server binds port 0 and reports the port the OS chose."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


async def async_wait_until(condition, what: str, deadline_s: float = DEADLINE_S):
    """`wait_until` for a coroutine `condition`, inside a client's event loop."""
    end = time.monotonic() + deadline_s
    while True:
        value = await condition()
        if value:
            return value
        if time.monotonic() > end:
            pytest.fail(f"{what}: not within {deadline_s:g} s")
        await asyncio.sleep(0.02)


def cycles(program, task: int = 0) -> int:
    return program.task_model().tasks[task].stats.cycles


def winder(speed: float, brake_model: str = ""):
    from st_runtime.machine import Machine
    from st_runtime.project import load_project
    from st_runtime.runtime.program import load

    project = load_project(WINDER / "stplc.toml")
    if brake_model:
        project.plant["parameters"] = {**project.plant.get("parameters", {}),
                                       "brake_model": brake_model}
    program = load(project.sources, timing="virtual", profile=project.cpu,
                   libraries=project.libraries)
    program.task_model(speed=speed)
    return project, program, Machine(program, project.coupling(program))


def linked(project, machine) -> Exchange:
    """An exchange of the project's HMI variables, attached to the machine's program."""
    exchange = Exchange(hmi_variables(machine, project.hmi_variables, project.hmi_units,
                                      project.hmi_writable))
    exchange.attach(machine.program)
    return exchange


# ------------------------------------------------------------------ the exchange

@pytest.mark.parametrize("type_name, value, status", [
    ("INT", 40000, "BadOutOfRange"), ("INT", 1.5, "BadTypeMismatch"),
    ("BOOL", 1, "BadTypeMismatch"), ("REAL", "x", "BadTypeMismatch"),
    ("REAL", float("inf"), "BadOutOfRange"), ("REAL", 1e39, "BadOutOfRange"),
    ("USINT", -1, "BadOutOfRange")])
def test_a_value_that_does_not_fit_is_refused_with_its_status(type_name, value, status):
    with pytest.raises(WriteRefused) as refused:
        convert(T.ELEMENTARY[type_name], value, "x")
    assert refused.value.status == status


def test_a_real_is_rounded_and_an_int_accepted_within_range():
    assert convert(T.ELEMENTARY["REAL"], 0.1, "x") == 0.10000000149011612
    assert convert(T.ELEMENTARY["INT"], -32768, "x") == -32768


def test_writes_land_at_the_next_scan_start_and_reads_see_whole_scans():
    project, program, machine = winder(speed=None)
    exchange = linked(project, machine)
    with pytest.raises(WriteRefused, match="read-only"):
        exchange.write("GLOBALS.hmiTension", 1.0)
    exchange.write("GLOBALS.hmiTensionSetpoint", 2500.0)
    assert program.instance("GLOBALS").read("hmiTensionSetpoint") == 800.0   # not yet
    # The main task scans: applied, clamped to the setpoint's 100..1500 N (hmi.st) and
    # written back.
    machine.run(20_000_000)
    assert program.instance("GLOBALS").read("hmiTensionSetpoint") == 1500.0
    assert exchange.read("GLOBALS.hmiTensionSetpoint") == 1500.0
    assert exchange.stats.writes_applied == 1 and exchange.stats.writes_refused == 1


# ------------------------------------------------------------------ OPC UA

@pytest.fixture(scope="module")
def opcua_winder():
    """One OPC UA server on the winder running at 50x real time, shared by the tests of
    this module that talk to it (starting an asyncua server takes about 2 s); each test
    leaves the plant as a running machine under the HMI's control."""
    from st_runtime.hmi_link.opcua import OpcUaServer

    project, program, machine = winder(speed=50.0)
    exchange = linked(project, machine)
    field = program.image.field
    field.set_input("%IX8.0", True)
    field.set_input("%IX8.2", True)
    server = OpcUaServer(exchange, port=0, name="winder")
    server.start()
    stop = threading.Event()

    def run() -> None:
        while not stop.is_set() and program.task_model().position_ns < 3600_000_000_000:
            machine.advance(100_000_000)

    runner = threading.Thread(target=run, daemon=True)
    runner.start()
    yield server, program
    stop.set()
    runner.join(timeout=10)
    server.stop()


def test_an_opcua_client_browses_reads_writes_and_the_plant_responds(opcua_winder):
    from asyncua import Client, ua

    server, program = opcua_winder

    async def session() -> None:
        async with Client(server.endpoint) as client:
            names = [(await n.read_browse_name()).Name for n in await client.nodes.objects.get_children()]
            assert "winder" in names
            tension = client.get_node("ns=2;s=GLOBALS.hmiTension")
            assert (await tension.read_browse_name()).Name == "hmiTension"
            unit = await (await tension.get_child(["2:EngineeringUnits"])).read_value()
            assert unit.DisplayName.Text == "N"
            assert await tension.read_data_type_as_variant_type() == ua.VariantType.Float
            # start the machine from the HMI, wait for top speed, change the setpoint
            # the operator waits for the ready lamp (the brake back at its hold after the
            # power-up E-stop; a press before it is refused), then presses run
            ready = client.get_node("ns=2;s=GLOBALS.hmiReadyToStart")
            await async_wait_until(ready.read_value, "the ready lamp")
            pressed = program.task_model().position_ns
            await client.get_node("ns=2;s=GLOBALS.hmiRun").write_value(
                ua.DataValue(ua.Variant(True, ua.VariantType.Boolean)))

            def reached(at_ns: int):
                return lambda: _true(program.task_model().position_ns >= at_ns)

            # top speed about 52 s after the start, the round-out's swing over by 100 s
            # (virtual time, 50x the wall's: 2.2 s; the deadline is for a loaded machine)
            await async_wait_until(reached(pressed + 110_000_000_000), "110 s after run",
                                   deadline_s=3 * DEADLINE_S)
            before = await tension.read_value()
            setpoint = client.get_node("ns=2;s=GLOBALS.hmiTensionSetpoint")
            await setpoint.write_value(ua.DataValue(ua.Variant(1200.0, ua.VariantType.Float)))
            started = program.task_model().position_ns
            await async_wait_until(reached(started + 30_000_000_000), "30 s after the write",
                                   deadline_s=3 * DEADLINE_S)
            after = await tension.read_value()
            assert abs(before - 800.0) < 20.0 and abs(after - 1200.0) < 30.0, (before, after)
            assert await setpoint.read_value() == 1200.0

    asyncio.run(session())


@pytest.mark.parametrize("node, variant, status", [
    ("GLOBALS.hmiTension", ("Float", 1.0), "BadNotWritable"),          # a display
    ("GLOBALS.hmiTensionSetpoint", ("Int16", 5), "BadTypeMismatch"),   # REAL takes Float
    ("GLOBALS.hmiModeRequest", ("Int32", 7), "BadOutOfRange"),         # not an enum value
])
def test_a_wrong_opcua_write_is_refused_with_a_status_and_changes_nothing(
        opcua_winder, node, variant, status):
    from asyncua import Client, ua

    server, program = opcua_winder

    async def session() -> None:
        async with Client(server.endpoint) as client:
            target = client.get_node(f"ns=2;s={node}")
            before = await target.read_value()
            with pytest.raises(ua.UaStatusCodeError) as refused:
                await target.write_value(ua.DataValue(ua.Variant(
                    variant[1], getattr(ua.VariantType, variant[0]))))
            assert refused.value.code == getattr(ua.StatusCodes, status)
            if node != "GLOBALS.hmiTension":
                # a write queued would land at the next scan start of any task: wait for
                # two scans, then read the variable in the program itself
                scanned = cycles(program)
                await async_wait_until(lambda: _true(cycles(program) > scanned + 1),
                                       "two more scans")
                instance, _, name = node.partition(".")
                assert program.instance(instance).read(name) == before

    asyncio.run(session())


async def _true(value) -> bool:
    return bool(value)


def test_every_refused_opcua_write_is_counted(opcua_winder):
    from asyncua import Client, ua

    server, program = opcua_winder
    refused_before = server.exchange.stats.writes_refused       # the server is shared

    async def session() -> None:
        async with Client(server.endpoint) as client:
            for node, value, vtype in [("GLOBALS.hmiTension", 1.0, "Float"),      # read-only
                                       ("GLOBALS.hmiTensionSetpoint", 5, "Int16"),  # the type
                                       ("GLOBALS.hmiModeRequest", 7, "Int32")]:    # the range
                with pytest.raises(ua.UaStatusCodeError):
                    await client.get_node(f"ns=2;s={node}").write_value(
                        ua.DataValue(ua.Variant(value, getattr(ua.VariantType, vtype))))

    asyncio.run(session())
    assert server.exchange.stats.writes_refused - refused_before == 3


def test_an_opcua_client_that_drops_does_not_stall_the_scans(opcua_winder):
    server, program = opcua_winder
    host, port = server.host, server.port
    raw = socket.create_connection((host, port))          # a client that vanishes:
    raw.sendall(b"HEL")                                   # half a hello, then gone
    raw.close()
    from asyncua import Client

    async def session() -> float:
        client = Client(server.endpoint)
        await client.connect()
        value = await client.get_node("ns=2;s=GLOBALS.hmiSpeed").read_value()
        client.uaclient.protocol.transport.abort()        # drops without closing
        return value

    asyncio.run(session())
    before = cycles(program)
    wait_until(lambda: cycles(program) > before + 100, "100 more scans")   # still scanning

    async def again() -> None:
        from asyncua import Client
        async with Client(server.endpoint) as client:
            await client.get_node("ns=2;s=GLOBALS.hmiTension").read_value()

    asyncio.run(again())


# ------------------------------------------------------------------ Modbus/TCP

@contextlib.contextmanager
def modbus_running(machine, duration_ns: int):
    """A Modbus server on the machine's image while the machine runs, in a thread of its
    own (paced as its task model is), until the block ends or `duration_ns` has run."""
    from st_runtime.hmi_link.modbus import ModbusServer

    exchange = Exchange([])
    exchange.attach(machine.program)
    server = ModbusServer(exchange, port=0)
    server.start()
    stop = threading.Event()

    def run() -> None:
        try:
            while not stop.is_set() and \
                    machine.program.task_model().position_ns < duration_ns:
                machine.advance(100_000_000)
        finally:
            machine.close()

    runner = threading.Thread(target=run, daemon=True)
    runner.start()
    try:
        yield server
    finally:
        stop.set()
        runner.join(timeout=10)
        server.stop()


ECHO = """
PROGRAM Echo
VAR
    fromHmi AT %MW0 : INT;      (* holding register 1024 *)
    toHmi   AT %QW2 : INT;      (* holding register 1 *)
    lamp    AT %QX0.3 : BOOL;   (* coil 3 *)
    button  AT %IX0.1 : BOOL;   (* discrete input 1 *)
END_VAR
    toHmi := fromHmi * 2;
    lamp := button;
END_PROGRAM
CONFIGURATION C
    TASK Main (INTERVAL := T#10ms, PRIORITY := 1);
    PROGRAM E WITH Main : Echo;
END_CONFIGURATION
"""


def test_modbus_input_registers_are_the_a_d_raw_values():
    from pymodbus.client import AsyncModbusTcpClient

    from st_runtime.hmi_link.modbus import ModbusServer

    # The paper's motor-like brake: its roll moves at the power-up E-stop, so the load cell
    # reads some tension after 3 s (the friction brake holds the web at 0 N then).
    project, program, machine = winder(speed=None, brake_model="motor")
    exchange = Exchange([])
    exchange.attach(program)
    field = program.image.field
    field.set_input("%IX8.0", True)
    field.set_input("%IX8.2", True)
    machine.run(3_000_000_000)       # E-stop released, brake holding: some tension
    server = ModbusServer(exchange, port=0)
    server.start()
    try:
        async def session() -> tuple[list, list]:
            client = AsyncModbusTcpClient("127.0.0.1", port=server.port)
            await client.connect()
            registers = (await client.read_input_registers(0, count=4)).registers
            bits = (await client.read_discrete_inputs(64, count=8)).bits[:8]
            client.close()
            return registers, bits
        registers, bits = asyncio.run(session())
    finally:
        server.stop()
    raw = [field.read_address(f"%IW{2 * n}", "INT") for n in range(4)]
    assert registers == raw and raw[0] > 0             # %IW0 the load cell, %IW2 speed ...
    assert bits[0] is True and bits[2] is True         # %IX8.0 and %IX8.2


def test_a_modbus_holding_register_write_reaches_the_program(tmp_path):
    from pymodbus.client import AsyncModbusTcpClient

    from st_runtime.machine import Machine
    from st_runtime.runtime.program import load

    source = tmp_path / "echo.st"
    source.write_text(ECHO)
    program = load([str(source)], timing="virtual")
    program.task_model(speed=1.0)
    machine = Machine(program)
    program.image.field.set_input("%IX0.1", True)
    with modbus_running(machine, 3_000_000_000) as server:
        async def session() -> tuple:
            client = AsyncModbusTcpClient("127.0.0.1", port=server.port)
            await client.connect()
            await client.write_register(1024, 21)           # %MW0, read by the program

            async def doubled_now() -> list:
                registers = (await client.read_holding_registers(1, count=1)).registers
                return registers if registers == [42] else []

            doubled = await async_wait_until(doubled_now, "toHmi = 2 * 21 read back")
            coils = (await client.read_coils(0, count=8)).bits[:8]
            outside = await client.read_holding_registers(4000, count=1)
            refused = await client.write_register(1023 + 5000, 1)
            client.close()
            return doubled, coils, outside, refused
        doubled, coils, outside, refused = asyncio.run(session())
    assert doubled == [42]                                  # toHmi := fromHmi * 2
    assert coils[3] is True                                 # lamp := button
    assert outside.isError() and refused.isError()          # illegal data address


@pytest.fixture(scope="module")
def modbus_winder():
    """The winder running at 20x real time (for at most an hour of its time) with a
    Modbus server, shared by the tests of this module that talk to it."""
    project, program, machine = winder(speed=20.0)
    with modbus_running(machine, 3600_000_000_000) as server:
        yield server, program


def test_a_modbus_client_that_drops_does_not_stall_the_scans(modbus_winder):
    server, program = modbus_winder
    raw = socket.create_connection(("127.0.0.1", server.port))
    raw.sendall(b"\x00\x01\x00\x00\x00\x06")            # half a request, then gone
    raw.close()
    before = cycles(program)
    wait_until(lambda: cycles(program) > before + 100, "100 more scans")


def test_every_refused_modbus_write_is_counted(modbus_winder):
    from pymodbus.client import AsyncModbusTcpClient

    server, program = modbus_winder
    refused_before = server.exchange.stats.writes_refused       # the server is shared

    async def session() -> list:
        client = AsyncModbusTcpClient("127.0.0.1", port=server.port)
        await client.connect()
        answers = [await client.write_register(6000, 1),                 # outside the tables
                   await client.write_registers(1023, [1, 2]),           # straddles %QW/%MW
                   await client.write_coil(60000, True)]
        client.close()
        return answers

    assert all(answer.isError() for answer in asyncio.run(session()))
    assert server.exchange.stats.writes_refused - refused_before == 4     # a value each


# ------------------------------------------------------------------ command line

def test_the_cli_serves_on_ports_the_os_chose_and_a_hostile_client_costs_one_line():
    """`--opcua 0 --modbus 0`: each server's line shows the port the OS chose; garbage
    sent to each is one line in the run's output, no traceback; Ctrl-C ends the run with
    the task table and the link's cost."""
    run = subprocess.Popen(
        [sys.executable, "-m", "st_runtime", "run", "programs/winder", "--duration", "600s",
         "--speed", "1", "--opcua", "0", "--modbus", "0"], cwd=ROOT, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE, text=True,
        # a shell that starts the suite in the background ignores SIGINT, and its
        # children inherit that: give the run Python's Ctrl-C back
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(run.stderr), daemon=True)
    reader.start()
    try:
        ports = wait_until(lambda: (lambda found: found if len(found) == 2 else None)(dict(
            re.findall(r"^stplc: (OpcUaServer|ModbusServer) on 127\.0\.0\.1:(\d+)$",
                       "".join(lines), re.M))), "both servers' lines")
        garbage = {"OpcUaServer": b"HELF" + struct.pack("<I", 8),     # a header, no body
                   "ModbusServer": struct.pack(">HHHBBHH", 1, 7, 6, 1, 3, 0, 1)}  # protocol 7
        for server, frame in garbage.items():
            assert int(ports[server]) != 0
            with socket.create_connection(("127.0.0.1", int(ports[server])),
                                          timeout=DEADLINE_S) as raw:
                raw.sendall(frame)
                assert raw.recv(100) == b""                 # closed by the server
        wait_until(lambda: all(any(line.startswith(f"stplc: {protocol}: client 127.0.0.1:")
                                   for line in lines) for protocol in ("OPC UA", "Modbus/TCP")),
                   "the two servers' lines about the garbage")
    finally:
        run.send_signal(signal.SIGINT)
        run.wait(timeout=60)
        reader.join(timeout=10)
    text = "".join(lines)
    assert run.returncode == 130 and "stplc: interrupted" in text, text
    assert "HMI link:" in text and "Traceback" not in text, text
    about_clients = [line for line in lines if ": client 127.0.0.1:" in line]
    assert len(about_clients) == 2 and all(line.rstrip().endswith("; connection closed")
                                           for line in about_clients), text


@pytest.mark.parametrize("endpoint", ["localhost:http", "127.0.0.1:15023:5"])
def test_a_bad_endpoint_is_a_usage_error(endpoint, stplc_here):
    done = stplc_here("run", "programs/winder", "--opcua", endpoint)
    assert done.returncode == 2 and f"'{endpoint}' is not [HOST:]PORT" in done.stderr


@pytest.fixture
def port_in_use():
    """A loopback port another socket listens on."""
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        yield taken.getsockname()[1]


def _run_serving(*options: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "st_runtime", "run", "programs/winder",
                           "--duration", "1s", *options], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("option", ["--opcua", "--modbus"])
def test_a_port_in_use_ends_the_command_before_the_run_with_one_line(option, port_in_use):
    done = _run_serving(option, f"127.0.0.1:{port_in_use}")
    assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr
    assert done.stderr.startswith(f"stplc: error: the HMI link could not listen: {option} "
                                  f"127.0.0.1:{port_in_use}: ")


def test_opcua_and_modbus_on_one_port_is_refused():
    port = str(free_port())
    done = _run_serving("--opcua", port, "--modbus", port)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert f"could not listen: --modbus 127.0.0.1:{port}: " in done.stderr
    assert "task statistics" not in done.stderr                  # the run did not start


def test_a_server_that_cannot_listen_raises_from_start_and_asyncua_logs_nothing(
        port_in_use, caplog):
    import logging

    from st_runtime.hmi_link.client_errors import LibraryLogRoute
    from st_runtime.hmi_link.modbus import ModbusServer
    from st_runtime.hmi_link.opcua import OpcUaServer

    def routes() -> int:          # the servers' filters on asyncua's loggers
        return sum(isinstance(f, LibraryLogRoute)
                   for name, logger in list(logging.Logger.manager.loggerDict.items())
                   if name.startswith("asyncua") and isinstance(logger, logging.Logger)
                   for f in logger.filters)

    before = routes()             # the module's running server has its own
    for server_class in (OpcUaServer, ModbusServer):
        server = server_class(Exchange([]), port=port_in_use)
        with pytest.raises(OSError, match="address already in use"):
            server.start()
    assert "error starting server" not in caplog.text
    assert routes() == before     # a server's route goes with it


# ------------------------------------------------------------------ OPC UA security

def _served(security):
    from st_runtime.hmi_link.opcua import OpcUaServer

    project, program, machine = winder(speed=None)
    exchange = linked(project, machine)
    machine.run(100_000_000)
    server = OpcUaServer(exchange, port=0, name="winder", security=security)
    server.start()
    return server


def test_with_users_configured_anonymous_clients_are_refused():
    from asyncua import Client

    from st_runtime.hmi_link.opcua import Security

    server = _served(Security(users={"operator": "s3cret"}))
    try:
        async def anonymous() -> None:
            async with Client(server.endpoint) as client:
                await client.get_node("ns=2;s=GLOBALS.hmiTension").read_value()

        async def wrong_password() -> None:
            client = Client(server.endpoint)
            client.set_user("operator")
            client.set_password("guess")
            async with client:
                pass

        async def operator() -> float:
            client = Client(server.endpoint)
            client.set_user("operator")
            client.set_password("s3cret")
            async with client:
                return await client.get_node("ns=2;s=GLOBALS.hmiSpeed").read_value()

        for attempt in (anonymous, wrong_password):
            with pytest.raises(Exception):
                asyncio.run(attempt())
        assert asyncio.run(operator()) == 0.0
    finally:
        server.stop()


def test_basic256sha256_signs_and_encrypts(tmp_path):
    from asyncua import Client
    from asyncua.crypto.cert_gen import setup_self_signed_certificate
    from cryptography.x509.oid import ExtendedKeyUsageOID

    from st_runtime.hmi_link.opcua import Security

    server = _served(Security("Basic256Sha256", tmp_path / "server.der", tmp_path / "server.pem"))
    try:
        assert (tmp_path / "server.der").exists()          # made self-signed on first start

        async def session() -> float:
            await setup_self_signed_certificate(
                tmp_path / "client.pem", tmp_path / "client.der", "urn:test:client",
                "127.0.0.1", [ExtendedKeyUsageOID.CLIENT_AUTH], {"commonName": "test"})
            client = Client(server.endpoint)
            await client.set_security_string(
                f"Basic256Sha256,SignAndEncrypt,{tmp_path / 'client.der'},{tmp_path / 'client.pem'}")
            async with client:
                return await client.get_node("ns=2;s=GLOBALS.hmiTensionSetpoint").read_value()

        async def plain() -> None:
            async with Client(server.endpoint) as client:
                await client.get_node("ns=2;s=GLOBALS.hmiTension").read_value()

        assert asyncio.run(session()) == 800.0
        with pytest.raises(Exception):
            asyncio.run(plain())                          # no unencrypted endpoint
    finally:
        server.stop()


def test_opcua_settings_of_the_project_are_checked(tmp_path, stplc_here):
    from st_runtime.project import ProjectError, load_project

    from conftest import copy_winder_without_scenarios

    target = copy_winder_without_scenarios(tmp_path / "w")
    text = (target / "stplc.toml").read_text()
    (target / "stplc.toml").write_text(text + '\n[hmi.opcua]\nsecurity = "Basic128"\n')
    with pytest.raises(ProjectError, match=r"\[hmi.opcua\] security must be"):
        load_project(target / "stplc.toml")
    (target / "stplc.toml").write_text(text + '\n[hmi.opcua]\nusers = { operator = "NO_SUCH_VAR_X" }\n')
    done = stplc_here("run", str(target), "--duration", "100ms", "--opcua", "0")
    assert done.returncode == 2 and "NO_SUCH_VAR_X" in done.stderr and "Traceback" not in done.stderr


def test_force_and_unforce_through_opcua_methods(opcua_winder):
    from asyncua import Client, ua

    server, program = opcua_winder

    async def session() -> None:
        async with Client(server.endpoint) as client:
            plc = await client.nodes.objects.get_child(["2:winder"])
            mode = client.get_node("ns=2;s=GLOBALS.hmiRegulatorMode")      # a display
            voltage = client.get_node("ns=2;s=GLOBALS.hmiEPVoltage")
            name = ua.Variant("GLOBALS.hmiEPVoltage", ua.VariantType.String)
            await plc.call_method("2:Force", name, ua.Variant(7.5, ua.VariantType.Float))

            async def read_as(wanted: bool) -> bool:
                return (await voltage.read_value() == 7.5) == wanted

            await async_wait_until(lambda: read_as(True), "the forced value read back")
            assert server.exchange.forced_text() == ["GLOBALS.hmiEPVoltage = 7.5"]
            with pytest.raises(ua.UaStatusCodeError) as refused:         # wrong type
                await plc.call_method("2:Force", name, ua.Variant(7, ua.VariantType.Int16))
            assert refused.value.code == ua.StatusCodes.BadInvalidArgument   # Part 4 5.11.2.4
            await plc.call_method("2:Unforce", name)
            assert server.exchange.forced_text() == []
            await async_wait_until(lambda: read_as(False), "the program driving it again")
            with pytest.raises(ua.UaStatusCodeError) as refused:         # not forced
                await plc.call_method("2:Unforce", name)
            assert refused.value.code == ua.StatusCodes.BadInvalidArgument
            await mode.read_value()

    asyncio.run(session())


def test_a_flooding_modbus_client_does_not_stall_the_scans(modbus_winder):
    from pymodbus.client import AsyncModbusTcpClient

    server, program = modbus_winder

    async def flood() -> tuple[int, float]:
        # At least 50 requests, for at least 1 s (more on a loaded machine): the scans are
        # then counted against the wall time the flood took, not a fixed second.
        client = AsyncModbusTcpClient("127.0.0.1", port=server.port)
        await client.connect()
        answered = 0
        start = time.monotonic()
        while answered <= 50 or time.monotonic() - start < 1.0:
            await client.read_input_registers(0, count=100)
            answered += 1
            if time.monotonic() - start > 20.0:
                break
        client.close()
        return answered, time.monotonic() - start

    before = program.task_model().tasks[0].stats.cycles
    answered, took = asyncio.run(flood())
    scanned = program.task_model().tasks[0].stats.cycles - before
    # 20x real time is ~2000 interrupts a wall second; a stalled machine would scan none.
    assert answered > 50 and scanned / took > 500, (answered, scanned, took)


def test_all_variables_and_the_io_image_over_opcua_and_an_io_force(tmp_path):
    from asyncua import Client, ua

    from st_runtime.hmi_link.exchange import all_variables, io_variables
    from st_runtime.hmi_link.opcua import OpcUaServer

    project, program, machine = winder(speed=None)
    names = all_variables(program)
    assert "Regulator.aiTensionRaw" in names and "GLOBALS.hmiTension" in names
    exchange = Exchange(hmi_variables(machine, names, {}, []) + io_variables(program))
    exchange.attach(program)
    program.image.field.set_input("%IX8.2", True)
    machine.run(1_000_000_000)
    server = OpcUaServer(exchange, port=0, name="winder")
    server.start()
    try:
        async def session() -> tuple:
            async with Client(server.endpoint) as client:
                io = await client.nodes.objects.get_child(["2:winder", "2:IO"])
                points = {(await n.read_browse_name()).Name for n in await io.get_children()}
                load_cell = await client.get_node("ns=2;s=%IW0").read_value()
                plc = await client.nodes.objects.get_child(["2:winder"])
                await plc.call_method("2:Force", ua.Variant("%IX8.2", ua.VariantType.String),
                                      ua.Variant(False, ua.VariantType.Boolean))
                return points, load_cell
        points, load_cell = asyncio.run(session())
        assert {"%IW0", "%IW2", "%IX8.2", "%QW0", "%QX8.1"} <= points
        assert load_cell == program.image.read_address("%IW0", "INT")
        machine.run(200_000_000)                   # the forced E-stop: FALSE = E-stop
        assert program.instance("GLOBALS").read("hmiEStopActive") is True
        assert program.image.field.read_address("%IX8.2") == 1     # the field is as it was
        assert exchange.forced_text() == ["%IX8.2 = False"]
        exchange.unforce("%IX8.2")
        machine.run(200_000_000)
        assert program.instance("GLOBALS").read("hmiEStopActive") is False
    finally:
        server.stop()


def test_plant_signals_in_the_hmi_list_are_served_read_only_and_cannot_be_writable(
        tmp_path, stplc_here):
    from conftest import copy_winder_without_scenarios

    project, program, machine = winder(speed=None)
    exchange = Exchange(hmi_variables(machine, ["plant.t1", "plant.p", "GLOBALS.hmiRun"],
                                      project.hmi_units, ["GLOBALS.hmiRun"]))
    exchange.attach(machine.program)
    machine.run(100_000_000)        # the E-stop of the power-up: the E/P's pressure rises
    pressure = machine.plant_values["p"]
    assert pressure > 0 and exchange.read("plant.p") == pytest.approx(pressure, rel=1e-6)
    with pytest.raises(WriteRefused, match="read-only") as refused:
        exchange.write("plant.t1", 500.0)
    assert refused.value.status == "BadNotWritable"
    target = copy_winder_without_scenarios(tmp_path / "w")
    text = (target / "stplc.toml").read_text()
    (target / "stplc.toml").write_text(text.replace(
        'variables = ["GLOBALS.hmiRun"', 'variables = ["plant.t1", "GLOBALS.hmiRun"').replace(
        'writable = ["GLOBALS.hmiRun"', 'writable = ["plant.t1", "GLOBALS.hmiRun"'))
    done = stplc_here("run", str(target), "--duration", "200ms", "--opcua", "0")
    assert done.returncode == 2 and "plant.t1 is not a program variable" in done.stderr
    assert "Traceback" not in done.stderr
