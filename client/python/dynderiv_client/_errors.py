"""Typed errors: one class per gRPC status the daemon answers with."""
from typing import NamedTuple


class FieldViolation(NamedTuple):
    """One refused field of a request: its path in the spec and why."""
    field: str
    description: str


class DynderivError(Exception):
    """A refused call. `code` is the gRPC status name ("INVALID_ARGUMENT",
    ...), `message` the daemon's text, `field_violations` every refused field
    of a bad request (empty for other errors)."""

    def __init__(self, code, message, field_violations=()):
        self.code = code
        self.message = message
        self.field_violations = tuple(FieldViolation(*v)
                                      for v in field_violations)
        lines = [f"{code}: {message}"]
        lines += [f"  {v.field}: {v.description}"
                  for v in self.field_violations
                  if f"{v.field}: {v.description}" not in message]
        super().__init__("\n".join(lines))


class InvalidArgumentError(DynderivError):
    """A bad spec or request; `field_violations` names every bad field."""


class AuthenticationError(DynderivError):
    """No token, or a token the daemon does not know (UNAUTHENTICATED)."""


class PermissionDeniedError(DynderivError):
    """The token's role may not do this (a read token submitting, another
    owner's case)."""


class NotFoundError(DynderivError):
    """No such case (or channel)."""


class FailedPreconditionError(DynderivError):
    """The case is not in a state that allows the call (results of a case
    still running, cancelling a finished one)."""


class ResourceExhaustedError(DynderivError):
    """A limit: the queue is full, the rate or size limit was passed."""


class UnavailableError(DynderivError):
    """The daemon cannot be reached or is shutting down."""


class DeadlineExceededError(DynderivError):
    """The call, or a wait, ran past its timeout."""


_BY_CODE = {
    "INVALID_ARGUMENT": InvalidArgumentError,
    "OUT_OF_RANGE": InvalidArgumentError,
    "UNAUTHENTICATED": AuthenticationError,
    "PERMISSION_DENIED": PermissionDeniedError,
    "NOT_FOUND": NotFoundError,
    "FAILED_PRECONDITION": FailedPreconditionError,
    "RESOURCE_EXHAUSTED": ResourceExhaustedError,
    "UNAVAILABLE": UnavailableError,
    "DEADLINE_EXCEEDED": DeadlineExceededError,
}


def error_for(code, message, field_violations=()):
    """The error class for a gRPC status code name."""
    return _BY_CODE.get(code, DynderivError)(code, message, field_violations)
