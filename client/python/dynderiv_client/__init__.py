"""Python script client of the dynderiv daemon (dynderiv.v1 over gRPC).

    from dynderiv_client import Client
    c = Client("127.0.0.1:50051", token="...")
    case = c.submit("cases/demo.json", tags=["ci"])
    final = c.wait(case["id"])
    for d in c.derivatives(case["id"])["derivatives"]:
        print(d["name"], d["method"], d["value"], d["std_error"])
    rows = c.query(geometry_family="OGIVE_CYLINDER", mach=(2.4, 2.6),
                   names=["Cm_q_plus_alphadot"])

Messages come back as dicts in the proto JSON mapping with the proto's
field names. Errors raise DynderivError with the gRPC code name, the
message and, for a bad spec, the field violations.

The generated stubs (dynderiv/v1/*_pb2.py) are written by the build into
build/<preset>/python; DYNDERIV_PYTHON_STUBS names another directory.
"""
import json
import os
import pathlib
import sys
import time
import uuid

__all__ = ["Client", "DynderivError", "FINISHED_STATES"]


def _add_stub_path():
    candidates = []
    if os.environ.get("DYNDERIV_PYTHON_STUBS"):
        candidates.append(pathlib.Path(os.environ["DYNDERIV_PYTHON_STUBS"]))
    root = pathlib.Path(__file__).resolve().parents[3]
    for preset in ("default", "release", "ci", "debug"):
        candidates.append(root / "build" / preset / "python")
    for c in candidates:
        if (c / "dynderiv" / "v1" / "service_pb2.py").exists():
            if str(c) not in sys.path:
                sys.path.insert(0, str(c))
            return
    raise ImportError(
        "dynderiv_client: generated stubs not found; build the project "
        "(cmake --build --preset default) or set DYNDERIV_PYTHON_STUBS")


_add_stub_path()

import grpc  # noqa: E402
from google.protobuf import json_format  # noqa: E402

from dynderiv.v1 import case_pb2  # noqa: E402,F401
from dynderiv.v1 import wire_compat_pb2  # noqa: E402
from dynderiv.v1 import service_pb2  # noqa: E402
from dynderiv.v1 import service_pb2_grpc  # noqa: E402

FINISHED_STATES = ("SUCCEEDED", "FAILED", "CANCELLED")


class DynderivError(Exception):
    """A refused call: code ("INVALID_ARGUMENT", ...), message, and the
    field violations [(field, description)] of a bad request."""

    def __init__(self, code, message, field_violations=()):
        super().__init__(f"{code}: {message}")
        self.code = code
        self.message = message
        self.field_violations = list(field_violations)


def _violations(error):
    for key, value in error.trailing_metadata() or ():
        if key != "grpc-status-details-bin":
            continue
        status = wire_compat_pb2.ErrorStatus.FromString(value)
        out = []
        for any_ in status.details:
            if any_.type_url.endswith("google.rpc.BadRequest"):
                bad = wire_compat_pb2.BadRequest.FromString(any_.value)
                out += [(v.field, v.description) for v in bad.field_violations]
        return out
    return []


def _raise(error):
    raise DynderivError(error.code().name, error.details(),
                        _violations(error)) from None


def _dict(message):
    return json_format.MessageToDict(message, preserving_proto_field_name=True,
                                     including_default_value_fields=True)


def _range(value, field):
    if value is None:
        return None
    if isinstance(value, (int, float)):
        value = (value, value)
    lo, hi = value
    r = service_pb2.Range()
    if lo is not None:
        r.min = lo
    if hi is not None:
        r.max = hi
    return r


class Client:
    """A connection to dynderivd. `address` defaults to $DYNDERIV_SERVER
    (else 127.0.0.1:50051), `token` to $DYNDERIV_TOKEN; `tls_ca` is a PEM
    file for a daemon serving TLS."""

    def __init__(self, address=None, token=None, tls_ca=None, timeout=60.0):
        self.address = address or os.environ.get("DYNDERIV_SERVER",
                                                 "127.0.0.1:50051")
        token = token if token is not None else os.environ.get("DYNDERIV_TOKEN")
        self._metadata = [("authorization", f"Bearer {token}")] if token else []
        self.timeout = timeout
        if tls_ca:
            creds = grpc.ssl_channel_credentials(pathlib.Path(tls_ca).read_bytes())
            self._channel = grpc.secure_channel(self.address, creds)
        else:
            self._channel = grpc.insecure_channel(self.address)
        self._stub = service_pb2_grpc.DerivativeServiceStub(self._channel)

    def close(self):
        self._channel.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _call(self, method, request, timeout=None):
        try:
            return method(request, metadata=self._metadata,
                          timeout=timeout or self.timeout)
        except grpc.RpcError as e:
            _raise(e)

    # ------------------------------------------------------------ cases

    def submit(self, spec, priority=0, tags=(), request_id=None, force=False):
        """Queues a case: `spec` is a dict, a JSON string or a path to a
        case file. Returns the case dict plus "existing" (True when the
        same request or the same spec had been submitted before)."""
        if isinstance(spec, (str, os.PathLike)) and not str(spec).lstrip().startswith("{"):
            spec = pathlib.Path(spec).read_text()
        if isinstance(spec, dict):
            spec = json.dumps(spec)
        message = case_pb2.CaseSpec()
        try:
            json_format.Parse(spec, message)
        except json_format.ParseError as e:
            raise DynderivError("INVALID_ARGUMENT", f"spec: {e}") from None
        message.tags.extend(t for t in tags if t not in message.tags)
        request = service_pb2.SubmitCaseRequest(
            spec=message, priority=priority, force=force,
            request_id=request_id or uuid.uuid4().hex)
        response = self._call(self._stub.SubmitCase, request)
        out = _dict(getattr(response, "case"))
        out["existing"] = response.existing
        return out

    def get(self, case_id):
        return _dict(self._call(self._stub.GetCase,
                                service_pb2.GetCaseRequest(id=case_id)))

    def list(self, states=(), tags=(), name_contains="", page_size=200):
        """Every matching case (all pages)."""
        token = ""
        while True:
            r = self._call(self._stub.ListCases, service_pb2.ListCasesRequest(
                states=[service_pb2.CaseState.Value(s) for s in states],
                tags=list(tags), name_contains=name_contains,
                page_size=page_size, page_token=token))
            for c in r.cases:
                yield _dict(c)
            token = r.next_page_token
            if not token:
                return

    def cancel(self, case_id):
        return _dict(self._call(self._stub.CancelCase,
                                service_pb2.CancelCaseRequest(id=case_id)))

    def watch(self, case_id, after_sequence=0, reconnect=True):
        """The case's events as dicts until its final state. A dropped
        connection is resumed from the last sequence seen."""
        cursor = after_sequence
        while True:
            try:
                stream = self._stub.WatchCase(
                    service_pb2.WatchCaseRequest(id=case_id,
                                                 after_sequence=cursor),
                    metadata=self._metadata)
                for event in stream:
                    cursor = event.sequence
                    yield _dict(event)
                return
            except grpc.RpcError as e:
                if reconnect and e.code() == grpc.StatusCode.UNAVAILABLE:
                    time.sleep(0.5)
                    continue
                _raise(e)

    def wait(self, case_id, timeout=None):
        """Blocks until the case has finished; returns the case."""
        deadline = None if timeout is None else time.monotonic() + timeout
        for _ in self.watch(case_id):
            if deadline is not None and time.monotonic() > deadline:
                raise DynderivError("DEADLINE_EXCEEDED",
                                    f"{case_id} still running after {timeout} s")
        return self.get(case_id)

    # ------------------------------------------------------------ results

    def derivatives(self, case_id, normalization=None):
        """Stored derivatives; normalization "L_OVER_2V" converts rates."""
        return _dict(self._call(self._stub.GetDerivatives,
                                service_pb2.GetDerivativesRequest(
                                    case_id=case_id,
                                    normalization=normalization or 0)))

    def history(self, case_id, channels=(), stride=1, from_step=0):
        """The time history: {"step": [...], channel: [...], ...}."""
        out = {"step": []}
        try:
            for chunk in self._stub.GetTimeHistory(
                    service_pb2.GetTimeHistoryRequest(
                        case_id=case_id, channels=list(channels),
                        stride=stride, from_step=from_step),
                    metadata=self._metadata, timeout=self.timeout):
                out["step"] += list(chunk.steps)
                for c in chunk.channels:
                    out.setdefault(c.name, []).extend(c.values)
        except grpc.RpcError as e:
            _raise(e)
        return out

    def query(self, geometry_family=None, geometry_parameters=None, mach=None,
              alpha_deg=None, reduced_frequency=None, amplitude_deg=None,
              cg_x_fraction=None, names=(), methods=(), normalization=None,
              page_size=1000):
        """Rows of the derivative database. Ranges are (min, max) with
        None for an open end, or one number for equality."""
        request = service_pb2.QueryDerivativesRequest(
            geometry_family=geometry_family or 0, names=list(names),
            methods=list(methods), normalization=normalization or 0,
            page_size=page_size)
        for field, value in (("mach", mach), ("alpha_deg", alpha_deg),
                             ("reduced_frequency", reduced_frequency),
                             ("amplitude_deg", amplitude_deg),
                             ("cg_x_fraction", cg_x_fraction)):
            r = _range(value, field)
            if r is not None:
                getattr(request, field).CopyFrom(r)
        for name, value in (geometry_parameters or {}).items():
            request.geometry_parameters[name].CopyFrom(_range(value, name))
        rows = []
        while True:
            r = self._call(self._stub.QueryDerivatives, request)
            rows += [_dict(row) for row in r.rows]
            if not r.next_page_token:
                return rows
            request.page_token = r.next_page_token

    def health(self, service="dynderiv.v1.DerivativeService"):
        """SERVING or NOT_SERVING, by grpc.health.v1 (no token needed)."""
        check = self._channel.unary_unary(
            "/grpc.health.v1.Health/Check",
            request_serializer=wire_compat_pb2.HealthCheckRequest.SerializeToString,
            response_deserializer=wire_compat_pb2.HealthCheckResponse.FromString)
        try:
            r = check(wire_compat_pb2.HealthCheckRequest(service=service),
                      timeout=self.timeout)
        except grpc.RpcError as e:
            _raise(e)
        return wire_compat_pb2.HealthCheckResponse.ServingStatus.Name(r.status)
