#!/usr/bin/env python3
"""Benchmark of the Python client's result tables (issue: the Python
package; target: to_dataframe() of a 10 000-row query in under a second).

Times the client's side of a query: a QueryDerivativesResponse of N rows
as it comes off the wire (bytes), parsed, turned into QueryRow dataclasses
and into a pandas DataFrame; and a time history of M samples × 12
channels into its DataFrame. Prints the median and the best of the
repeats (time.perf_counter); the figures are read by people, never
asserted (Google Benchmark has no Python binding in Debian, so this is
timeit's loop in a script). CI smoke-runs it with --repeats 1.

    python_client_bench.py [--rows 10000] [--samples 100000] [--repeats 7]
"""
import argparse
import pathlib
import statistics
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2]
                       / "client" / "python"))

from dynderiv_client import History, QueryResult, QueryRow  # noqa: E402
from dynderiv_client._stubs import service_pb2  # noqa: E402

CHANNELS = ("t", "alpha_deg", "theta_deg", "q", "CN", "CA", "Cm", "CL", "CD",
            "inner_iterations", "residual_drop", "inner_converged")


def wire_response(rows):
    r = service_pb2.QueryDerivativesResponse()
    names = ("Cm_alpha", "Cm_q_plus_alphadot", "CN_alpha", "CN_q_plus_alphadot")
    for i in range(rows):
        row = r.rows.add(mach=1.5 + 0.001 * i, alpha_deg=0.0,
                         reduced_frequency=0.05, amplitude_deg=1.0,
                         cg_x_fraction=0.55, case_name=f"case {i // 20}")
        d = row.derivative
        d.name = names[i % 4]
        d.method = ("integral", "fft", "czt", "phase", "regression")[i % 5]
        d.value = -10.0 + 1e-4 * i
        d.std_error = 1e-3
        d.normalization = 1
        d.is_rate = i % 2 == 1
        d.reference_length = 1.0
        d.reference_area = 0.785
        d.moment_center.x = 5.5
        p = d.provenance
        p.case_id = f"c-{i // 20:06d}"
        p.spec_hash = "ab" * 32
        p.solver_version = "0.1.0"
        p.grid_cells = 172000
        p.cycles_used = 3
        p.time.seconds = 1_800_000_000 + i
        p.quality = 1
        p.solves = 300
    return r.SerializeToString()


def query_to_frame(data):
    response = service_pb2.QueryDerivativesResponse.FromString(data)
    return QueryResult([QueryRow.from_proto(r) for r in response.rows]) \
        .to_dataframe()


def history_to_frame(samples):
    history = History("c-000001", tuple(range(samples)),
                      {c: tuple(float(i) for i in range(samples))
                       for c in CHANNELS})
    return lambda: history.to_dataframe()


def measure(name, call, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = call()
        times.append(time.perf_counter() - start)
    print(f"{name:<44} median {statistics.median(times) * 1e3:8.1f} ms   "
          f"best {min(times) * 1e3:8.1f} ms   ({len(result)} rows, "
          f"{repeats} repeats)")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rows", type=int, default=10000)
    p.add_argument("--samples", type=int, default=100000)
    p.add_argument("--repeats", type=int, default=7)
    args = p.parse_args()
    data = wire_response(args.rows)
    measure(f"query: {args.rows} rows, wire bytes -> DataFrame",
            lambda: query_to_frame(data), args.repeats)
    rows = QueryResult(QueryRow.from_proto(r) for r in
                       service_pb2.QueryDerivativesResponse.FromString(data).rows)
    measure(f"query: {args.rows} QueryRows -> DataFrame", rows.to_dataframe,
            args.repeats)
    measure(f"history: {args.samples} samples x {len(CHANNELS)} channels",
            history_to_frame(args.samples), args.repeats)


if __name__ == "__main__":
    main()
