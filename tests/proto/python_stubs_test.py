"""The generated Python stubs carry the service and read every case file."""
import glob
import os
import sys

from google.protobuf import json_format

from dynderiv.v1 import case_pb2, service_pb2, service_pb2_grpc

# DESIGN.md's eight, and issue 16's grid uploads.
RPCS = {"SubmitCase", "GetCase", "ListCases", "CancelCase", "WatchCase",
        "GetTimeHistory", "GetDerivatives", "QueryDerivatives", "UploadGrid",
        "GetGrid", "ListGrids", "DeleteGrid"}


def main(cases_dir):
    service = service_pb2.DESCRIPTOR.services_by_name["DerivativeService"]
    methods = {m.name for m in service.methods}
    assert methods == RPCS, methods
    assert hasattr(service_pb2_grpc, "DerivativeServiceStub")
    files = sorted(glob.glob(os.path.join(cases_dir, "*.json")))
    assert files, "no case files"
    for path in files:
        with open(path) as f:
            spec = json_format.Parse(f.read(), case_pb2.CaseSpec())
        assert spec.name, path
        assert spec.geometry.WhichOneof("shape"), path
        assert spec.motion.WhichOneof("kind"), path
    try:
        json_format.Parse('{"name": "x", "mach": 2}', case_pb2.CaseSpec())
    except json_format.ParseError as e:
        assert "mach" in str(e)
    else:
        raise AssertionError("unknown field accepted")
    print(f"ok: {len(files)} case files, {len(methods)} RPCs")


if __name__ == "__main__":
    main(sys.argv[1])
