"""Results as plain Python: frozen dataclasses built from the daemon's
messages, and tables of them that become pandas DataFrames.

Conventions (the daemon's, DESIGN.md): angles in degrees where a name ends
in `_deg`; nondimensional time t·V∞/Lref; static derivatives per radian;
rate derivatives per q·Lref/V∞ (normalization "L_OVER_V") or per
q·Lref/(2V∞) ("L_OVER_2V"), as each value's `normalization` says.
"""
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
import datetime

from google.protobuf import json_format

from ._stubs import case_pb2, service_pb2

FINISHED_STATES = ("SUCCEEDED", "FAILED", "CANCELLED")

# Units of the history channels (the daemon's history_channels.h).
CHANNEL_UNITS = {
    "t": "t·V∞/Lref", "alpha_deg": "deg", "theta_deg": "deg",
    "q": "q·Lref/V∞", "z": "Lref", "CN": "1", "CA": "1", "CY": "1",
    "Cl": "1", "Cm": "1", "Cn": "1", "CL": "1", "CD": "1",
    "inner_iterations": "count", "residual": "R* (per volume)",
    "residual_drop": "orders of ten", "inner_converged": "0/1",
    "load_change": "fraction of the loads' amplitude",
    "initial_residual": "R* (per volume)",
}

# Units of the derivative table's columns.
DERIVATIVE_UNITS = {
    "value": "per rad (static); per q·Lref/V∞ or q·Lref/(2V∞) (rates, "
             "see normalization)",
    "std_error": "as value",
    "mach": "1", "alpha_deg": "deg", "reduced_frequency": "ω·Lref/V∞",
    "amplitude_deg": "deg", "cg_x_fraction": "x / body length",
    "reference_length": "the geometry's length unit",
    "reference_area": "that unit squared",
    "moment_center_x": "the geometry's length unit",
    "moment_center_y": "the geometry's length unit",
    "moment_center_z": "the geometry's length unit",
}

_STATE_NAME = service_pb2.CaseState.Name
_QUALITY_NAME = service_pb2.ResultQuality.Name
_NORMALIZATION_NAME = case_pb2.Normalization.Name


def _time(ts):
    if ts.seconds == 0 and ts.nanos == 0:
        return None
    return datetime.datetime.fromtimestamp(
        ts.seconds + ts.nanos * 1e-9, tz=datetime.timezone.utc)


def _pandas():
    try:
        import pandas
    except ImportError:
        raise ImportError("to_dataframe() needs pandas: pip install "
                          "'dynderiv-client[pandas]' (Debian: "
                          "python3-pandas)") from None
    return pandas


@dataclass(frozen=True)
class Progress:
    """A running case's position and its latest loads."""
    step: int
    total_steps: int
    cycle: int
    percent: float
    eta_seconds: float
    inner_residual_drop: float
    inner_iterations: int
    coefficients: Mapping[str, float] = field(default_factory=dict)

    @classmethod
    def from_proto(cls, p):
        return cls(p.step, p.total_steps, p.cycle, p.percent, p.eta_seconds,
                   p.inner_residual_drop, p.inner_iterations,
                   dict(p.coefficients))


@dataclass(frozen=True)
class Grid:
    """A grid uploaded to the daemon, named in case specs by `sha256`
    (grid.uploaded_grid). `existing`: an upload found the content stored
    already."""
    sha256: str
    name: str
    format: str
    size_bytes: int
    blocks: int
    cells: int
    owners: tuple
    upload_time: datetime.datetime | None
    existing: bool = False

    @classmethod
    def from_proto(cls, g):
        return cls(g.sha256, g.name, service_pb2.GridFormat.Name(g.format),
                   g.size_bytes, g.blocks, g.cells, tuple(g.owners),
                   _time(g.upload_time), g.existing)


@dataclass(frozen=True)
class Case:
    """A case in the daemon's queue or store. `spec` is the stored spec as a
    dict in the proto JSON mapping; `existing` is True when a submit found
    the same request or the same spec submitted before."""
    id: str
    name: str
    state: str
    spec: dict
    spec_hash: str
    priority: int
    tags: tuple
    owner: str
    submit_time: datetime.datetime | None
    start_time: datetime.datetime | None
    end_time: datetime.datetime | None
    error: str
    progress: Progress | None
    existing: bool = False

    @property
    def finished(self):
        return self.state in FINISHED_STATES

    @classmethod
    def from_proto(cls, c, existing=False):
        spec = json_format.MessageToDict(c.spec,
                                         preserving_proto_field_name=True)
        return cls(c.id, c.spec.name, _STATE_NAME(c.state), spec, c.spec_hash,
                   c.priority, tuple(c.tags), c.owner, _time(c.submit_time),
                   _time(c.start_time), _time(c.end_time), c.error,
                   Progress.from_proto(c.progress)
                   if c.HasField("progress") else None, existing)


@dataclass(frozen=True)
class Provenance:
    """Where a stored derivative came from."""
    case_id: str
    spec_hash: str
    solver_version: str
    grid_cells: int
    cycles_used: int
    time: datetime.datetime | None
    quality: str
    solves: int
    unconverged_solves: int

    @classmethod
    def from_proto(cls, p):
        return cls(p.case_id, p.spec_hash, p.solver_version, p.grid_cells,
                   p.cycles_used, _time(p.time), _QUALITY_NAME(p.quality),
                   p.solves, p.unconverged_solves)


@dataclass(frozen=True)
class Derivative:
    """One identified (or estimated) derivative with its standard error.
    Units: see the module docstring and `normalization`."""
    name: str
    method: str
    value: float
    std_error: float
    normalization: str
    is_rate: bool
    reference_length: float
    reference_area: float
    moment_center: tuple
    provenance: Provenance | None

    @classmethod
    def from_proto(cls, d):
        mc = d.moment_center
        return cls(d.name, d.method, d.value, d.std_error,
                   _NORMALIZATION_NAME(d.normalization), d.is_rate,
                   d.reference_length, d.reference_area, (mc.x, mc.y, mc.z),
                   Provenance.from_proto(d.provenance)
                   if d.HasField("provenance") else None)


def _derivative_columns(derivatives):
    """Column lists of a derivative table, in a fixed order."""
    cols = {k: [] for k in (
        "case_id", "name", "method", "value", "std_error", "normalization",
        "is_rate", "quality", "cycles_used", "grid_cells", "solver_version",
        "spec_hash", "reference_length", "reference_area", "moment_center_x",
        "moment_center_y", "moment_center_z", "time")}
    for d in derivatives:
        p = d.provenance
        cols["case_id"].append(p.case_id if p else "")
        cols["name"].append(d.name)
        cols["method"].append(d.method)
        cols["value"].append(d.value)
        cols["std_error"].append(d.std_error)
        cols["normalization"].append(d.normalization)
        cols["is_rate"].append(d.is_rate)
        cols["quality"].append(p.quality if p else "")
        cols["cycles_used"].append(p.cycles_used if p else 0)
        cols["grid_cells"].append(p.grid_cells if p else 0)
        cols["solver_version"].append(p.solver_version if p else "")
        cols["spec_hash"].append(p.spec_hash if p else "")
        cols["reference_length"].append(d.reference_length)
        cols["reference_area"].append(d.reference_area)
        cols["moment_center_x"].append(d.moment_center[0])
        cols["moment_center_y"].append(d.moment_center[1])
        cols["moment_center_z"].append(d.moment_center[2])
        cols["time"].append(p.time if p else None)
    return cols


def _frame(columns, units, **attrs):
    pandas = _pandas()
    frame = pandas.DataFrame(columns)
    if "time" in frame:
        frame["time"] = pandas.to_datetime(frame["time"], utc=True)
    frame.attrs["units"] = {k: v for k, v in units.items() if k in frame}
    frame.attrs.update(attrs)
    return frame


@dataclass(frozen=True)
class Derivatives(Sequence):
    """A case's stored derivatives (a sequence of Derivative), the motion's
    frequency, the cycles identified and the identification's warnings."""
    derivatives: tuple
    frequency: float
    cycles_used: int
    warnings: tuple

    @classmethod
    def from_proto(cls, r):
        return cls(tuple(Derivative.from_proto(d) for d in r.derivatives),
                   r.frequency, r.cycles_used, tuple(r.warnings))

    def __getitem__(self, index):
        return self.derivatives[index]

    def __len__(self):
        return len(self.derivatives)

    def get(self, name, method=None):
        """The derivative `name` (by `method`, else the first one stored).
        Raises KeyError naming what there is."""
        for d in self.derivatives:
            if d.name == name and (method is None or d.method == method):
                return d
        have = sorted({(d.name, d.method) for d in self.derivatives})
        raise KeyError(f"no derivative {name!r}"
                       + (f" by {method!r}" if method else "")
                       + f"; stored: {have}")

    def to_dataframe(self):
        return _frame(_derivative_columns(self.derivatives), DERIVATIVE_UNITS,
                      frequency=self.frequency, cycles_used=self.cycles_used,
                      warnings=list(self.warnings))


@dataclass(frozen=True)
class Event:
    """One event of a case's stream: exactly one of state, progress,
    derivatives or message is set (`kind` says which)."""
    sequence: int
    time: datetime.datetime | None
    case_id: str
    state: str | None = None
    progress: Progress | None = None
    derivatives: Derivatives | None = None
    message: str | None = None

    @property
    def kind(self):
        for k in ("state", "progress", "derivatives", "message"):
            if getattr(self, k) is not None:
                return k
        return None

    @classmethod
    def from_proto(cls, e):
        kind = e.WhichOneof("event")
        payload = {}
        if kind == "state":
            payload["state"] = _STATE_NAME(e.state)
        elif kind == "progress":
            payload["progress"] = Progress.from_proto(e.progress)
        elif kind == "derivatives":
            payload["derivatives"] = Derivatives.from_proto(e.derivatives)
        elif kind == "message":
            payload["message"] = e.message
        return cls(e.sequence, _time(e.time), e.case_id, **payload)


@dataclass(frozen=True)
class QueryRow:
    """A row of the derivative database: a derivative and its case's
    condition."""
    derivative: Derivative
    mach: float
    alpha_deg: float
    reduced_frequency: float
    amplitude_deg: float
    cg_x_fraction: float
    case_name: str
    flow_model: str = "EULER"  # EULER, LAMINAR or RANS_SA
    time_method: str = "DUAL_TIME"  # DUAL_TIME or HARMONIC_BALANCE
    # RANS_SA run with Spalart's compressibility correction (SA-comp).
    sa_compressibility_correction: bool = False

    @classmethod
    def from_proto(cls, r):
        return cls(Derivative.from_proto(r.derivative), r.mach, r.alpha_deg,
                   r.reduced_frequency, r.amplitude_deg, r.cg_x_fraction,
                   r.case_name,
                   case_pb2.FlowSpec.Model.Name(r.flow_model or
                                                case_pb2.FlowSpec.EULER),
                   service_pb2.TimeMethod.Name(r.time_method or
                                               service_pb2.DUAL_TIME),
                   r.sa_compressibility_correction)


class QueryResult(Sequence):
    """The rows a query found, in the daemon's order."""

    def __init__(self, rows):
        self.rows = tuple(rows)

    def __getitem__(self, index):
        return self.rows[index]

    def __len__(self):
        return len(self.rows)

    def __repr__(self):
        return f"QueryResult({len(self.rows)} rows)"

    def to_dataframe(self):
        """One row per derivative: its case's condition (mach, alpha_deg,
        reduced_frequency, amplitude_deg, cg_x_fraction, case_name,
        flow_model, time_method, sa_compressibility_correction), the
        value and its standard error, normalization and provenance; units in
        `frame.attrs["units"]`."""
        cols = {"case_name": [r.case_name for r in self.rows],
                "mach": [r.mach for r in self.rows],
                "alpha_deg": [r.alpha_deg for r in self.rows],
                "reduced_frequency": [r.reduced_frequency for r in self.rows],
                "amplitude_deg": [r.amplitude_deg for r in self.rows],
                "cg_x_fraction": [r.cg_x_fraction for r in self.rows],
                "flow_model": [r.flow_model for r in self.rows],
                "time_method": [r.time_method for r in self.rows],
                "sa_compressibility_correction":
                    [r.sa_compressibility_correction for r in self.rows]}
        cols.update(_derivative_columns(r.derivative for r in self.rows))
        return _frame(cols, DERIVATIVE_UNITS)


@dataclass(frozen=True)
class History:
    """A case's time history: the physical step of each sample and one
    sequence of values per channel (`history["Cm"]`)."""
    case_id: str
    steps: tuple
    channels: Mapping[str, tuple]

    def __getitem__(self, channel):
        try:
            return self.channels[channel]
        except KeyError:
            raise KeyError(f"no channel {channel!r}; channels: "
                           f"{list(self.channels)}") from None

    def __len__(self):
        return len(self.steps)

    def to_dataframe(self):
        """Indexed by step, one column per channel; units in
        `frame.attrs["units"]`."""
        pandas = _pandas()
        frame = pandas.DataFrame(
            {name: list(values) for name, values in self.channels.items()},
            index=pandas.Index(list(self.steps), name="step"))
        frame.attrs["units"] = {c: CHANNEL_UNITS.get(c, "") for c in frame}
        frame.attrs["case_id"] = self.case_id
        return frame
