"""dynderiv-client: the Python client of the dynderiv daemon.

    from dynderiv_client import Client
    with Client("127.0.0.1:50051", token="...") as c:
        case = c.submit("cases/demo.json", tags=["notebook"])
        c.wait(case.id, progress=True)
        damping = c.derivatives(case.id).get("Cm_q_plus_alphadot")
        print(damping.value, "±", damping.std_error)
        table = c.query(geometry_family="OGIVE_CYLINDER", mach=(2.4, 2.6),
                        names=["Cm_q_plus_alphadot"]).to_dataframe()

Results are frozen dataclasses (Case, Event, Derivatives, Derivative,
QueryResult, History); `to_dataframe()` needs pandas (the `pandas` extra).
Refused calls raise DynderivError subclasses.
"""
from ._errors import (AuthenticationError, DeadlineExceededError,
                      DynderivError, FailedPreconditionError, FieldViolation,
                      InvalidArgumentError, NotFoundError,
                      PermissionDeniedError, ResourceExhaustedError,
                      UnavailableError)
from ._types import (CHANNEL_UNITS, DERIVATIVE_UNITS, FINISHED_STATES, Case,
                     Derivative, Derivatives, Event, Grid, History, Progress,
                     Provenance, QueryResult, QueryRow)
from ._client import Client

try:
    from ._version import __version__
except ImportError:  # the source tree, or an editable install
    try:
        from importlib.metadata import PackageNotFoundError, version
        __version__ = version("dynderiv-client")
    except PackageNotFoundError:
        __version__ = "0+source"

__all__ = [
    "AuthenticationError", "CHANNEL_UNITS", "Case", "Client",
    "DERIVATIVE_UNITS", "DeadlineExceededError", "Derivative", "Derivatives",
    "DynderivError", "Event", "FINISHED_STATES", "FailedPreconditionError",
    "FieldViolation", "Grid", "History", "InvalidArgumentError", "NotFoundError",
    "PermissionDeniedError", "Progress", "Provenance", "QueryResult",
    "QueryRow", "ResourceExhaustedError", "UnavailableError", "__version__",
]
