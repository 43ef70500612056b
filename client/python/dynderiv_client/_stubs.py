"""The generated dynderiv.v1 stubs: installed with the package, or, when the
package is used from the source tree, those a CMake build wrote into
build/<preset>/python ($DYNDERIV_PYTHON_STUBS names another directory)."""
import os
import pathlib
import sys


def _add_build_tree_stubs():
    candidates = []
    if os.environ.get("DYNDERIV_PYTHON_STUBS"):
        candidates.append(pathlib.Path(os.environ["DYNDERIV_PYTHON_STUBS"]))
    root = pathlib.Path(__file__).resolve().parents[3]
    candidates += [root / "build" / p / "python"
                   for p in ("default", "release", "ci", "debug")]
    for c in candidates:
        if (c / "dynderiv" / "v1" / "service_pb2.py").exists():
            if str(c) not in sys.path:
                sys.path.insert(0, str(c))
            return
    raise ImportError(
        "dynderiv_client: the generated dynderiv.v1 stubs were not found; "
        "install the package (pip install ./client/python), build the "
        "project, or set DYNDERIV_PYTHON_STUBS")


if os.environ.get("DYNDERIV_PYTHON_STUBS"):
    _add_build_tree_stubs()
try:
    from dynderiv.v1 import case_pb2, service_pb2, service_pb2_grpc  # noqa: F401
    from dynderiv.v1 import wire_compat_pb2  # noqa: F401
except ImportError:
    _add_build_tree_stubs()
    from dynderiv.v1 import case_pb2, service_pb2, service_pb2_grpc  # noqa: F401
    from dynderiv.v1 import wire_compat_pb2  # noqa: F401
