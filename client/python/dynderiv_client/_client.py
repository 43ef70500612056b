"""The connection to dynderivd (dynderiv.v1.DerivativeService over gRPC)."""
import hashlib
import json
import os
import pathlib
import re
import time
import uuid

import grpc
from google.protobuf import json_format

from ._errors import (DeadlineExceededError, InvalidArgumentError, error_for)
from ._progress import progress_bar
from ._stubs import case_pb2, service_pb2, service_pb2_grpc, wire_compat_pb2
from ._types import (Case, Derivatives, Event, Grid, History, QueryResult,
                     QueryRow)

_NORMALIZATIONS = {"L_OVER_V": case_pb2.L_OVER_V, "L/V": case_pb2.L_OVER_V,
                   "L_OVER_2V": case_pb2.L_OVER_2V,
                   "L/2V": case_pb2.L_OVER_2V}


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
    raise error_for(error.code().name, error.details(),
                    _violations(error)) from None


def _normalization(value):
    if value is None:
        return case_pb2.NORMALIZATION_UNSPECIFIED
    if value in _NORMALIZATIONS:
        return _NORMALIZATIONS[value]
    raise InvalidArgumentError(
        "INVALID_ARGUMENT",
        f"normalization: {value!r} is not one of L_OVER_V, L_OVER_2V "
        "(or L/V, L/2V)", [("normalization", f"{value!r} not allowed")])


def _enum(enum, value, field):
    if value is None:
        return 0
    try:
        return enum.Value(value)
    except ValueError:
        allowed = [n for n in enum.keys() if not n.endswith("UNSPECIFIED")]
        raise InvalidArgumentError(
            "INVALID_ARGUMENT",
            f"{field}: {value!r} is not one of {', '.join(allowed)}",
            [(field, f"{value!r} not allowed")]) from None


def _range(value, field):
    if value is None:
        return None
    if isinstance(value, (int, float)):
        value = (value, value)
    try:
        lo, hi = value
    except (TypeError, ValueError):
        raise InvalidArgumentError(
            "INVALID_ARGUMENT",
            f"{field}: {value!r} is not a number or a (min, max) pair",
            [(field, "expected a number or (min, max)")]) from None
    r = service_pb2.Range()
    if lo is not None:
        r.min = lo
    if hi is not None:
        r.max = hi
    return r


def _spec_message(spec):
    """A CaseSpec from a dict, a JSON text or a path to a case file."""
    if isinstance(spec, case_pb2.CaseSpec):
        copy = case_pb2.CaseSpec()
        copy.CopyFrom(spec)  # submit adds tags: never to the caller's message
        return copy
    if isinstance(spec, os.PathLike) or (
            isinstance(spec, str) and not spec.lstrip().startswith("{")):
        path = pathlib.Path(spec)
        try:
            spec = path.read_text()
        except OSError as e:
            raise InvalidArgumentError(
                "INVALID_ARGUMENT", f"spec: cannot read case file {path}: "
                f"{e.strerror}", [("spec", f"{path}: {e.strerror}")]) from None
    if isinstance(spec, dict):
        spec = json.dumps(spec)
    message = case_pb2.CaseSpec()
    try:
        json_format.Parse(spec, message)
    except json_format.ParseError as e:
        raise InvalidArgumentError("INVALID_ARGUMENT", f"spec: {e}",
                                   [("spec", str(e))]) from None
    return message


class Client:
    """A connection to dynderivd.

    `address` defaults to $DYNDERIV_SERVER (else 127.0.0.1:50051), `token`
    to $DYNDERIV_TOKEN; `tls_ca` is a PEM file for a daemon serving TLS;
    `timeout` bounds each unary call, in seconds. Every refused call raises a
    DynderivError subclass (InvalidArgumentError with the field violations,
    AuthenticationError, PermissionDeniedError, NotFoundError, ...).
    """

    def __init__(self, address=None, token=None, tls_ca=None, timeout=60.0):
        self.address = address or os.environ.get("DYNDERIV_SERVER",
                                                 "127.0.0.1:50051")
        token = token if token is not None else os.environ.get("DYNDERIV_TOKEN")
        self._metadata = [("authorization", f"Bearer {token}")] if token else []
        self.timeout = timeout
        if tls_ca:
            creds = grpc.ssl_channel_credentials(
                pathlib.Path(tls_ca).read_bytes())
            self._channel = grpc.secure_channel(self.address, creds)
        else:
            self._channel = grpc.insecure_channel(self.address)
        self._stub = service_pb2_grpc.DerivativeServiceStub(self._channel)

    def __repr__(self):
        return f"Client({self.address!r})"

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

    def submit(self, spec, priority=0, tags=(), request_id=None, force=False,
               grid=None, upload_grid_files=True):
        """Queues a case. `spec` is a dict, a JSON text, a path to a case
        file or a CaseSpec message. A repeated `request_id`, or a spec
        submitted before (unless `force`), returns that case with
        `existing=True`. `grid`, a path to a local CGNS or Plot3D file, is
        uploaded (upload_grid) and the case runs on it; without it, a
        grid.cgns_file or grid.plot3d_file the spec names is uploaded
        (relative to the case file, or to the working directory) unless
        `upload_grid_files` is False (the daemon then refuses the path)."""
        base = (pathlib.Path(spec).parent
                if isinstance(spec, (str, os.PathLike))
                and not str(spec).lstrip().startswith("{") else pathlib.Path())
        message = _spec_message(spec)
        message.tags.extend(t for t in tags if t not in message.tags)
        g = message.grid
        if grid is None and upload_grid_files and (g.cgns_file
                                                   or g.plot3d_file):
            grid = base / (g.cgns_file or g.plot3d_file)
            fmt = "CGNS" if g.cgns_file else "PLOT3D"
        else:
            fmt = None
        if grid is not None:
            uploaded = self.upload_grid(grid, format=fmt)
            g.ClearField("cgns_file")
            g.ClearField("plot3d_file")
            g.uploaded_grid = uploaded.sha256
        request = service_pb2.SubmitCaseRequest(
            spec=message, priority=priority, force=force,
            request_id=request_id or uuid.uuid4().hex)
        response = self._call(self._stub.SubmitCase, request)
        return Case.from_proto(getattr(response, "case"),
                               existing=response.existing)

    def get(self, case_id):
        """The case with this id ("c-000012")."""
        return Case.from_proto(self._call(
            self._stub.GetCase, service_pb2.GetCaseRequest(id=case_id)))

    def list(self, states=(), tags=(), name_contains="", page_size=200):
        """Every matching case, newest first, fetched page by page."""
        request = service_pb2.ListCasesRequest(
            states=[_enum(service_pb2.CaseState, s, "states") for s in states],
            tags=list(tags), name_contains=name_contains, page_size=page_size)
        while True:
            r = self._call(self._stub.ListCases, request)
            for c in r.cases:
                yield Case.from_proto(c)
            if not r.next_page_token:
                return
            request.page_token = r.next_page_token

    def cancel(self, case_id):
        """Cancels a queued or running case; returns it."""
        return Case.from_proto(self._call(
            self._stub.CancelCase, service_pb2.CancelCaseRequest(id=case_id)))

    def watch(self, case_id, after_sequence=0, reconnect=True):
        """The case's events (Event) until its final state. A dropped
        connection is resumed after the last sequence seen."""
        cursor = after_sequence
        while True:
            try:
                stream = self._stub.WatchCase(
                    service_pb2.WatchCaseRequest(id=case_id,
                                                 after_sequence=cursor),
                    metadata=self._metadata)
                for event in stream:
                    cursor = event.sequence
                    yield Event.from_proto(event)
                return
            except grpc.RpcError as e:
                if reconnect and e.code() == grpc.StatusCode.UNAVAILABLE:
                    time.sleep(0.5)
                    continue
                _raise(e)

    def wait(self, case_id, timeout=None, progress=False):
        """Blocks until the case has finished and returns it. `progress`
        shows a progress bar (tqdm's when installed). Raises
        DeadlineExceededError after `timeout` seconds."""
        deadline = None if timeout is None else time.monotonic() + timeout
        bar = progress_bar(case_id) if progress else None
        try:
            for event in self.watch(case_id):
                if bar and event.progress:
                    p = event.progress
                    cm = p.coefficients.get("Cm")
                    bar.update(p.percent, f"cycle {p.cycle}"
                               + (f", Cm {cm:+.4f}" if cm is not None else ""))
                if deadline is not None and time.monotonic() > deadline:
                    raise DeadlineExceededError(
                        "DEADLINE_EXCEEDED",
                        f"{case_id} still running after {timeout} s")
        finally:
            if bar:
                bar.close()
        return self.get(case_id)

    # ------------------------------------------------------------ grids

    def upload_grid(self, path, format=None, name=None, chunk_bytes=64 << 10):
        """Uploads a grid file (Grid); case specs then name it by its
        sha256 in grid.uploaded_grid. `format` "CGNS" or "PLOT3D" (default:
        CGNS for a .cgns name or an HDF5/ADF file). The same bytes are
        stored once however often, and by whomever, they are uploaded."""
        path = pathlib.Path(path)
        try:
            data = path.read_bytes()
        except OSError as e:
            raise InvalidArgumentError(
                "INVALID_ARGUMENT", f"grid: cannot read {path}: {e.strerror}",
                [("grid", f"{path}: {e.strerror}")]) from None
        if format is None:
            format = "CGNS" if (path.suffix.lower() == ".cgns"
                                or data.startswith(b"\x89HDF\r\n\x1a\n")
                                or b"ADF Database Version" in data[:32]) \
                else "PLOT3D"
        # A label the daemon takes: what a name may not hold replaced.
        label = re.sub(r"[^A-Za-z0-9 _.+\-:,()]", "_", path.name[:128])
        header = service_pb2.UploadGridRequest.Header(
            name=name or label or "grid",
            format=_enum(service_pb2.GridFormat, format, "format"),
            size_bytes=len(data), sha256=hashlib.sha256(data).hexdigest())

        def messages():
            yield service_pb2.UploadGridRequest(header=header)
            for start in range(0, len(data), chunk_bytes):
                yield service_pb2.UploadGridRequest(
                    chunk=data[start:start + chunk_bytes])
        try:
            response = self._stub.UploadGrid(messages(),
                                             metadata=self._metadata)
        except grpc.RpcError as e:
            _raise(e)
        return Grid.from_proto(response)

    def grid(self, sha256):
        """One of your uploaded grids (any, with the admin role)."""
        return Grid.from_proto(self._call(
            self._stub.GetGrid, service_pb2.GetGridRequest(sha256=sha256)))

    def grids(self):
        """Your uploaded grids (every one, with the admin role), newest
        first."""
        r = self._call(self._stub.ListGrids, service_pb2.ListGridsRequest())
        return [Grid.from_proto(g) for g in r.grids]

    def delete_grid(self, sha256):
        """Drops your ownership of the grid; True when the file went with
        it (no owner left)."""
        return self._call(
            self._stub.DeleteGrid,
            service_pb2.DeleteGridRequest(sha256=sha256)).removed

    # ------------------------------------------------------------ results

    def derivatives(self, case_id, normalization=None):
        """A finished case's derivatives (Derivatives). `normalization`
        "L_OVER_2V" gives rate derivatives per q·Lref/(2V∞)."""
        return Derivatives.from_proto(self._call(
            self._stub.GetDerivatives, service_pb2.GetDerivativesRequest(
                case_id=case_id, normalization=_normalization(normalization))))

    def history(self, case_id, channels=(), stride=1, from_step=0):
        """The case's time history (History): every `stride`-th step from
        `from_step`, the named channels (all when empty)."""
        steps = []
        values = {}
        try:
            for chunk in self._stub.GetTimeHistory(
                    service_pb2.GetTimeHistoryRequest(
                        case_id=case_id, channels=list(channels),
                        stride=stride, from_step=from_step),
                    metadata=self._metadata, timeout=self.timeout):
                steps.extend(chunk.steps)
                for c in chunk.channels:
                    values.setdefault(c.name, []).extend(c.values)
        except grpc.RpcError as e:
            _raise(e)
        return History(case_id, tuple(steps),
                       {k: tuple(v) for k, v in values.items()})

    def query(self, geometry_family=None, geometry_parameters=None, mach=None,
              alpha_deg=None, reduced_frequency=None, amplitude_deg=None,
              cg_x_fraction=None, names=(), methods=(), qualities=(),
              flow_models=(), time_methods=(), normalization=None,
              page_size=1000, sa_compressibility_correction=None):
        """Rows of the derivative database (QueryResult; .to_dataframe()).
        Ranges are (min, max) with None for an open end, or one number for
        equality; `geometry_parameters` maps a spec path
        ("section.thickness_ratio") to a range; `qualities`
        ("ITERATIONS_CONVERGED", ...) keeps only results of that quality;
        `flow_models` ("EULER", "LAMINAR", "RANS_SA") those of the models,
        `time_methods` ("DUAL_TIME", "HARMONIC_BALANCE") those solved so;
        `sa_compressibility_correction` True keeps the RANS_SA cases run
        with Spalart's compressibility correction, False the cases without
        it, None (the default) both."""
        request = service_pb2.QueryDerivativesRequest(
            geometry_family=_enum(service_pb2.GeometryFamily, geometry_family,
                                  "geometry_family"),
            names=list(names), methods=list(methods),
            qualities=[_enum(service_pb2.ResultQuality, q, "qualities")
                       for q in qualities],
            flow_models=[_enum(case_pb2.FlowSpec.Model, m, "flow_models")
                         for m in flow_models],
            time_methods=[_enum(service_pb2.TimeMethod, m, "time_methods")
                          for m in time_methods],
            normalization=_normalization(normalization), page_size=page_size)
        if sa_compressibility_correction is not None:
            if not isinstance(sa_compressibility_correction, bool):
                raise InvalidArgumentError(
                    "INVALID_ARGUMENT",
                    "sa_compressibility_correction: "
                    f"{sa_compressibility_correction!r} is not True, False "
                    "or None",
                    [("sa_compressibility_correction",
                      f"{sa_compressibility_correction!r} not allowed")])
            request.sa_compressibility_correction = \
                sa_compressibility_correction
        for field, value in (("mach", mach), ("alpha_deg", alpha_deg),
                             ("reduced_frequency", reduced_frequency),
                             ("amplitude_deg", amplitude_deg),
                             ("cg_x_fraction", cg_x_fraction)):
            r = _range(value, field)
            if r is not None:
                getattr(request, field).CopyFrom(r)
        for name, value in (geometry_parameters or {}).items():
            request.geometry_parameters[name].CopyFrom(
                _range(value, f"geometry_parameters[{name}]"))
        rows = []
        while True:
            r = self._call(self._stub.QueryDerivatives, request)
            rows += [QueryRow.from_proto(row) for row in r.rows]
            if not r.next_page_token:
                return QueryResult(rows)
            request.page_token = r.next_page_token

    def health(self, service="dynderiv.v1.DerivativeService"):
        """"SERVING" or "NOT_SERVING", by grpc.health.v1 (no token needed)."""
        check = self._channel.unary_unary(
            "/grpc.health.v1.Health/Check",
            request_serializer=wire_compat_pb2.HealthCheckRequest
            .SerializeToString,
            response_deserializer=wire_compat_pb2.HealthCheckResponse
            .FromString)
        try:
            r = check(wire_compat_pb2.HealthCheckRequest(service=service),
                      timeout=self.timeout)
        except grpc.RpcError as e:
            _raise(e)
        return wire_compat_pb2.HealthCheckResponse.ServingStatus.Name(r.status)
