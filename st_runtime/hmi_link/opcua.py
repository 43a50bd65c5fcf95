"""The OPC UA server of the HMI link (asyncua), in its own thread and event loop.

Address space: `Objects/<project>/<instance>/<variable>`, node ids `ns=2;s=<instance>.
<variable>` (e.g. `ns=2;s=GLOBALS.hmiTension`), browse and display names the ST names;
I/O points in `Objects/<project>/IO` by address (`ns=2;s=%IW0`). `Force(name, value)` and
`Unforce(name)` methods on the project's object force variables and I/O points.
IEC types map to OPC UA types: BOOL Boolean, SINT SByte, INT Int16, DINT Int32, LINT
Int64, USINT/BYTE Byte, UINT/WORD UInt16, UDINT/DWORD UInt32, ULINT/LWORD UInt64, REAL
Float, LREAL Double, STRING String, enums Int32, TIME/LTIME Int64 (ms). A variable with a
unit in `[hmi.units]` (or one its plant declares) has an `EngineeringUnits` property
(EUInformation), a plant signal with both bounds of a range (an FMU's min and max) an
`EURange` property (Range).

`Security` configures a user/password check and the Basic256Sha256 policy (the project's
`[hmi.opcua]` table); by default the server is anonymous and unencrypted, on loopback.

Values are pushed from the exchange (the last completed scan) every `PUSH_S`, so reads
and subscriptions see whole scans. Client writes go through a filter in front of
asyncua's attribute service: a variable the project marks writable is checked (type,
range) and queued for the next scan start, answering Good; anything else is refused
with BadNotWritable, BadTypeMismatch or BadOutOfRange and changes nothing.
"""

from __future__ import annotations

import asyncio
import hmac
import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

from ..semantics import types as T
from .exchange import Exchange, Variable, WriteRefused
from .threaded import ThreadedServer

PUSH_S = 0.05
"""How often the server copies the exchange's values into its address space (s)."""

NAMESPACE = "urn:stplc:plc"

_VARIANTS = {"BOOL": "Boolean", "SINT": "SByte", "INT": "Int16", "DINT": "Int32",
             "LINT": "Int64", "USINT": "Byte", "BYTE": "Byte", "UINT": "UInt16",
             "WORD": "UInt16", "UDINT": "UInt32", "DWORD": "UInt32", "ULINT": "UInt64",
             "LWORD": "UInt64", "REAL": "Float", "LREAL": "Double", "TIME": "Int64",
             "LTIME": "Int64"}


def variant_type(var_type: T.Type) -> str:
    """The OPC UA variant type name for an ST type (ValueError if it has none)."""
    s = T.strip(var_type)
    if isinstance(s, T.EnumType):
        return "Int32"
    if isinstance(s, T.StringType):
        return "String"
    if isinstance(s, T.Elementary) and s.name in _VARIANTS:
        return _VARIANTS[s.name]
    raise ValueError(f"{getattr(s, 'name', s)} has no OPC UA mapping here")


def _to_opcua(var_type: T.Type, value: Any) -> Any:
    """A variable's value as the OPC UA variant holds it (TIME: ns -> ms)."""
    s = T.strip(var_type)
    if isinstance(s, T.Elementary) and s.category == "time":
        return int(value) // 1_000_000
    return value


def _from_opcua(var_type: T.Type, value: Any) -> Any:
    s = T.strip(var_type)
    if isinstance(s, T.Elementary) and s.category == "time" and isinstance(value, int) \
            and not isinstance(value, bool):
        return value * 1_000_000
    return value


class _WriteFilter:
    """Stands in front of asyncua's attribute service: client writes to the PLC's
    variables go to the exchange, others on to asyncua."""

    def __init__(self, service: Any, nodes: dict[Any, tuple[Variable, Any]],
                 exchange: Exchange):
        self._service = service
        self._nodes = nodes          # node id -> (variable, its variant type)
        self._exchange = exchange

    def __getattr__(self, name: str) -> Any:
        return getattr(self._service, name)

    async def write(self, params: Any, user: Any = None) -> list[Any]:
        from asyncua import ua

        results: list[Any] = []
        others = []
        for item in params.NodesToWrite:
            known = self._nodes.get(item.NodeId)
            if known is None or item.AttributeId != ua.AttributeIds.Value:
                results.append(None)
                others.append(item)
                continue
            variable, vtype = known
            try:
                variant = item.Value.Value if item.Value is not None else None
                if variant is None or variant.VariantType != vtype:
                    self._exchange.count_refused()
                    raise WriteRefused("BadTypeMismatch", f"{variable.name} takes a "
                                       f"{vtype.name}")
                self._exchange.write(variable.name, _from_opcua(variable.type, variant.Value))
                results.append(ua.StatusCode(ua.StatusCodes.Good))
            except WriteRefused as refused:
                results.append(ua.StatusCode(getattr(ua.StatusCodes, refused.status)))
        if others:
            rest = iter(await self._service.write(ua.WriteParameters(NodesToWrite=others),
                                                  user=user) if user is not None else
                        await self._service.write(ua.WriteParameters(NodesToWrite=others)))
            results = [r if r is not None else next(rest) for r in results]
        return results


SECURITY_POLICIES = ("None", "Basic256Sha256")


@dataclass
class Security:
    """How clients must connect. `policy` "None" (plain) or "Basic256Sha256" (signed and
    encrypted, with the server's certificate and key: PEM key, DER certificate, made
    self-signed on first start if the files do not exist). `users` maps user names to
    their passwords; when given, anonymous clients are refused."""

    policy: str = "None"
    certificate: Optional[Path] = None
    private_key: Optional[Path] = None
    users: dict[str, str] = field(default_factory=dict)


def _password_check(users: dict[str, str]) -> Any:
    """An asyncua user manager that accepts the given users and passwords only."""
    from asyncua.crypto.permission_rules import User, UserRole
    from asyncua.server.user_managers import UserManager

    class Passwords(UserManager):
        def get_user(self, iserver: Any, username: Optional[str] = None,
                     password: Optional[str] = None, certificate: Any = None) -> Any:
            expected = users.get(username or "")
            if expected is not None and password is not None and \
                    hmac.compare_digest(expected, password):
                return User(role=UserRole.User)
            return None

    return Passwords()


class OpcUaServer(ThreadedServer):
    """The OPC UA server over an exchange (see ThreadedServer for start and stop)."""

    thread_name = "opcua"

    def __init__(self, exchange: Exchange, host: str = "127.0.0.1", port: int = 4840,
                 name: str = "stplc", security: Optional[Security] = None):
        super().__init__(exchange, host, port)
        self.name = name
        self.security = security or Security()
        self.endpoint = f"opc.tcp://{host}:{port}/stplc/"

    async def _add_force_methods(self, root: Any, index: int, nodes: dict) -> None:
        """`Force(name, value)` and `Unforce(name)` on the project's object, as PLC
        programming tools offer them: the value is held at every scan start."""
        from asyncua import ua

        types = {v[0].name: v[2] for v in nodes.values()}

        def status(refused: WriteRefused) -> ua.StatusCode:
            return ua.StatusCode(getattr(ua.StatusCodes, refused.status))

        async def force(parent: Any, name: Any, value: Any) -> Any:
            try:
                vtype = types.get(name.Value)
                if vtype is None:
                    raise WriteRefused("BadNodeIdUnknown", f"no variable {name.Value}")
                if value.VariantType != vtype:
                    raise WriteRefused("BadTypeMismatch", f"{name.Value} takes a {vtype.name}")
                variable = self.exchange.variables[name.Value]
                self.exchange.force(name.Value, _from_opcua(variable.type, value.Value))
            except WriteRefused as refused:
                return status(refused)
            return []

        async def unforce(parent: Any, name: Any) -> Any:
            try:
                self.exchange.unforce(name.Value)
            except WriteRefused as refused:
                return status(refused)
            return []

        await root.add_method(index, "Force", force,
                              [ua.VariantType.String, ua.VariantType.Variant], [])
        await root.add_method(index, "Unforce", unforce, [ua.VariantType.String], [])

    async def _serve(self) -> None:
        from asyncua import Server, ua

        for name in ("asyncua", "asyncua.server", "asyncua.uaprotocol"):
            logging.getLogger(name).setLevel(logging.ERROR)   # its start-up chatter
        security = self.security
        server = Server(user_manager=_password_check(security.users) if security.users
                        else None)
        await server.init()
        server.set_endpoint(self.endpoint)
        if security.policy == "Basic256Sha256":
            from asyncua.crypto.cert_gen import setup_self_signed_certificate
            from cryptography.x509.oid import ExtendedKeyUsageOID

            await setup_self_signed_certificate(
                security.private_key, security.certificate, NAMESPACE, self.host,
                [ExtendedKeyUsageOID.SERVER_AUTH], {"commonName": f"stplc {self.name}"})
            await server.load_certificate(str(security.certificate))
            await server.load_private_key(str(security.private_key))
            server.set_security_policy([ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt])
        else:
            server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
        server.set_identity_tokens([ua.UserNameIdentityToken] if security.users
                                   else [ua.AnonymousIdentityToken])
        server.set_server_name(f"stplc {self.name}")
        index = await server.register_namespace(NAMESPACE)
        root = await server.nodes.objects.add_object(index, self.name)
        folders: dict[str, Any] = {}
        nodes: dict[Any, tuple[Variable, Any, Any]] = {}
        for variable in self.exchange.variables.values():
            instance, _, path = ("IO", "", variable.name) if variable.name.startswith("%") \
                else variable.name.partition(".")
            if instance not in folders:
                folders[instance] = await root.add_object(ua.NodeId(instance, index),
                                                          ua.QualifiedName(instance, index))
            vtype = getattr(ua.VariantType, variant_type(variable.type))
            node = await folders[instance].add_variable(
                ua.NodeId(variable.name, index), ua.QualifiedName(path, index),
                ua.Variant(_to_opcua(variable.type, variable.read()), vtype))
            if variable.writable:
                await node.set_writable()
            if variable.unit:
                await node.add_property(index, "EngineeringUnits", ua.EUInformation(
                    NamespaceUri="http://www.opcfoundation.org/UA/units/un/cefact",
                    UnitId=-1, DisplayName=ua.LocalizedText(variable.unit),
                    Description=ua.LocalizedText(variable.unit)))
            if variable.range is not None and None not in variable.range:
                # OPC UA's EURange: the range the value is expected in (a plant's bounds).
                await node.add_property(index, "EURange", ua.Range(
                    Low=float(variable.range[0]), High=float(variable.range[1])))
            nodes[node.nodeid] = (variable, node, vtype)
        await self._add_force_methods(root, index, nodes)
        server.iserver.attribute_service = _WriteFilter(
            server.iserver.attribute_service, {k: (v[0], v[2]) for k, v in nodes.items()},
            self.exchange)
        await _start_quietly(server)
        try:
            self._listening()
            last: dict[Any, Any] = {}
            while not self._stop.is_set():
                for nodeid, (variable, node, vtype) in nodes.items():
                    value = _to_opcua(variable.type, self.exchange.read(variable.name))
                    if last.get(nodeid, object()) != value:
                        last[nodeid] = value
                        await server.write_attribute_value(
                            nodeid, ua.DataValue(ua.Variant(value, vtype)))
                try:
                    await asyncio.wait_for(self._stop.wait(), PUSH_S)
                except asyncio.TimeoutError:
                    pass
        finally:
            await server.stop()


async def _start_quietly(server: Any) -> None:
    """Start an asyncua server without its log of a failed start: asyncua logs the error
    with its traceback, then raises it, and the caller reports it (a port in use)."""
    logger = logging.getLogger("asyncua.server.server")

    def no_traceback(record: logging.LogRecord) -> bool:
        return record.exc_info is None

    logger.addFilter(no_traceback)
    try:
        await server.start()
    finally:
        logger.removeFilter(no_traceback)
