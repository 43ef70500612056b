"""The PEP 517 build backend of dynderiv-client: builds offline.

pip builds a package in an isolated environment whose build requirements it
fetches from a package index; Debian's python3-setuptools is not visible
there, and the machines dynderiv runs on reach no index. This backend needs
nothing beyond the standard library, so `pip install ./client/python` works
as it is. It generates the gRPC stubs with Debian's `protoc` and
`grpc_python_plugin` (packages protobuf-compiler, protobuf-compiler-grpc;
$PROTOC and $GRPC_PYTHON_PLUGIN name others) and writes the wheel
(PEP 427) itself. The distribution's version is the daemon's: the
`project(dynderiv VERSION ...)` of the top-level CMakeLists.txt, or, in an
sdist, the PKG-INFO it carries.
"""
import base64
import hashlib
import os
import pathlib
import re
import shutil
import subprocess
import tarfile
import tempfile
import tomllib
import zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent  # client/python
PACKAGE = "dynderiv_client"
TAG = "py3-none-any"


class BuildError(RuntimeError):
    pass


def _project():
    with open(ROOT / "pyproject.toml", "rb") as f:
        return tomllib.load(f)["project"]


def _version():
    cmake = ROOT.parent.parent / "CMakeLists.txt"
    if cmake.exists():
        m = re.search(r"project\(\s*dynderiv\s+VERSION\s+([0-9][0-9.]*)",
                      cmake.read_text())
        if m:
            return m.group(1)
    pkg_info = ROOT / "PKG-INFO"
    if pkg_info.exists():
        m = re.search(r"^Version: (\S+)$", pkg_info.read_text(), re.M)
        if m:
            return m.group(1)
    raise BuildError(f"no version: neither {cmake} (project(dynderiv VERSION "
                     f"x.y.z)) nor {pkg_info} found")


def _proto_root():
    for candidate in (os.environ.get("DYNDERIV_PROTO_DIR"), ROOT / "proto",
                      ROOT.parent.parent / "proto"):
        if candidate and (pathlib.Path(candidate) / "dynderiv" / "v1").is_dir():
            return pathlib.Path(candidate)
    raise BuildError("the dynderiv .proto files were not found: expected "
                     f"{ROOT.parent.parent / 'proto'}/dynderiv/v1 or "
                     "$DYNDERIV_PROTO_DIR")


def _tool(env, name, package):
    path = os.environ.get(env) or shutil.which(name)
    if not path:
        raise BuildError(f"{name} not found (Debian package {package}; "
                         f"or set ${env})")
    return path


def _generate_stubs(out):
    """Writes dynderiv/v1/*_pb2{,_grpc}.py(i) under `out`."""
    protos = _proto_root()
    files = sorted(str(p.relative_to(protos))
                   for p in (protos / "dynderiv" / "v1").glob("*.proto"))
    protoc = _tool("PROTOC", "protoc", "protobuf-compiler")
    plugin = _tool("GRPC_PYTHON_PLUGIN", "grpc_python_plugin",
                   "protobuf-compiler-grpc")
    command = [protoc, f"-I{protos}", f"--python_out={out}",
               f"--pyi_out={out}", f"--grpc_python_out={out}",
               f"--plugin=protoc-gen-grpc_python={plugin}", *files]
    r = subprocess.run(command, cwd=protos, capture_output=True, text=True)
    if r.returncode != 0:
        raise BuildError(f"protoc failed ({' '.join(command)}):\n{r.stderr}")
    for package in (out / "dynderiv", out / "dynderiv" / "v1"):
        (package / "__init__.py").write_text("")


def _metadata(version):
    p = _project()
    lines = ["Metadata-Version: 2.1", f"Name: {p['name']}",
             f"Version: {version}", f"Summary: {p['description']}"]
    if "requires-python" in p:
        lines.append(f"Requires-Python: {p['requires-python']}")
    if "license" in p:
        lines.append(f"License: {p['license']['text']}")
    for requirement in p.get("dependencies", []):
        lines.append(f"Requires-Dist: {requirement}")
    for extra, requirements in p.get("optional-dependencies", {}).items():
        lines.append(f"Provides-Extra: {extra}")
        for requirement in requirements:
            lines.append(f'Requires-Dist: {requirement}; extra == "{extra}"')
    readme = ROOT / p["readme"] if "readme" in p else None
    if readme and readme.exists():
        lines.append("Description-Content-Type: text/markdown")
        return "\n".join(lines) + "\n\n" + readme.read_text()
    return "\n".join(lines) + "\n"


def _dist_name():
    return re.sub(r"[-_.]+", "_", _project()["name"]).lower()


def _record_hash(data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest())
    return "sha256=" + digest.rstrip(b"=").decode()


def _write_wheel(wheel_directory, files):
    """files: {archive path: bytes}; adds .dist-info. Returns the name."""
    version = _version()
    name = _dist_name()
    info = f"{name}-{version}.dist-info"
    files = dict(files)
    files[f"{info}/METADATA"] = _metadata(version).encode()
    files[f"{info}/WHEEL"] = (
        "Wheel-Version: 1.0\nGenerator: dynderiv_build\n"
        f"Root-Is-Purelib: true\nTag: {TAG}\n").encode()
    tops = sorted({path.split("/")[0] for path in files
                   if not path.startswith(info) and "/" in path})
    files[f"{info}/top_level.txt"] = ("\n".join(tops) + "\n").encode()
    record = [f"{path},{_record_hash(data)},{len(data)}"
              for path, data in files.items()]
    record.append(f"{info}/RECORD,,")
    files[f"{info}/RECORD"] = ("\n".join(record) + "\n").encode()
    wheel = f"{name}-{version}-{TAG}.whl"
    with zipfile.ZipFile(pathlib.Path(wheel_directory) / wheel, "w",
                         zipfile.ZIP_DEFLATED) as z:
        for path, data in files.items():
            # A fixed date: the same sources give the same wheel.
            z.writestr(zipfile.ZipInfo(path, (2020, 1, 1, 0, 0, 0)), data,
                       zipfile.ZIP_DEFLATED)
    return wheel


def _stub_files():
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp)
        _generate_stubs(out)
        return {p.relative_to(out).as_posix(): p.read_bytes()
                for p in sorted(out.rglob("*")) if p.is_file()}


def _package_files():
    src = ROOT / PACKAGE
    files = {p.relative_to(ROOT).as_posix(): p.read_bytes()
             for p in sorted(src.rglob("*"))
             if p.is_file() and "__pycache__" not in p.parts
             and p.suffix in (".py", ".typed")}
    files[f"{PACKAGE}/_version.py"] = (
        f'__version__ = "{_version()}"\n').encode()
    return files


# ---------------------------------------------------------------- PEP 517

def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []


def get_requires_for_build_editable(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    return _write_wheel(wheel_directory, {**_package_files(), **_stub_files()})


def build_editable(wheel_directory, config_settings=None,
                   metadata_directory=None):
    """PEP 660: the package from this source tree (a .pth entry), the
    generated stubs installed as files."""
    pth = {f"{_dist_name()}.pth": (str(ROOT) + "\n").encode()}
    return _write_wheel(wheel_directory, {**pth, **_stub_files()})


def build_sdist(sdist_directory, config_settings=None):
    version = _version()
    base = f"{_dist_name()}-{version}"
    sdist = f"{base}.tar.gz"
    protos = _proto_root()
    members = [(p, p.relative_to(ROOT).as_posix())
               for p in sorted(ROOT.rglob("*"))
               if p.is_file() and "__pycache__" not in p.parts
               and (p.relative_to(ROOT).parts[0] in
                    (PACKAGE, "_build_backend", "examples")
                    or p.name in ("pyproject.toml", "README.md"))]
    members += [(p, "proto/" + p.relative_to(protos).as_posix())
                for p in sorted((protos / "dynderiv" / "v1").glob("*.proto"))]
    with tempfile.TemporaryDirectory() as tmp:
        pkg_info = pathlib.Path(tmp) / "PKG-INFO"
        pkg_info.write_text(_metadata(version))
        members.append((pkg_info, "PKG-INFO"))
        with tarfile.open(pathlib.Path(sdist_directory) / sdist, "w:gz",
                          format=tarfile.PAX_FORMAT) as tar:
            for path, arcname in members:
                tar.add(path, arcname=f"{base}/{arcname}", recursive=False)
    return sdist
