#!/usr/bin/env python3
"""CI gate: fail when a derivative of a configuration moved.

Submits the case (the daemon answers at once from its database when the
same physics was computed before), waits for it, and compares one
derivative with a reference value:

    check_derivative.py CASE.json --derivative Cm_q_plus_alphadot \\
        --method integral --expected -10.92 --tolerance 0.02

The reference is --expected (a number kept in the repository), or
--baseline-case ID (a case already in the database). --tolerance is
relative (0.02 = 2 %); --absolute-tolerance adds an absolute floor for
values near zero. Exit 0: within tolerance; 1: moved; 2: the case failed
or the derivative is missing; 3: the daemon refused or could not be
reached. The server and token come from --server / --token or
DYNDERIV_SERVER / DYNDERIV_TOKEN.
"""
import argparse
import pathlib
import sys

try:
    from dynderiv_client import Client, DynderivError
except ImportError:  # not installed: the package in this source tree
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
    from dynderiv_client import Client, DynderivError


def pick(derivatives, name, method):
    try:
        return derivatives.get(name, method)
    except KeyError:
        return None


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("case", help="case file (JSON CaseSpec)")
    p.add_argument("--derivative", default="Cm_q_plus_alphadot")
    p.add_argument("--method", default="integral")
    reference = p.add_mutually_exclusive_group(required=True)
    reference.add_argument("--expected", type=float)
    reference.add_argument("--baseline-case")
    p.add_argument("--tolerance", type=float, default=0.02)
    p.add_argument("--absolute-tolerance", type=float, default=0.0)
    p.add_argument("--server")
    p.add_argument("--token")
    p.add_argument("--timeout", type=float, default=3600.0,
                   help="seconds to wait for the case")
    args = p.parse_args()
    try:
        client = Client(args.server, token=args.token)
        case = client.submit(args.case, tags=["ci-check"])
        final = client.wait(case.id, timeout=args.timeout)
        if final.state != "SUCCEEDED":
            print(f"{case.id}: {final.state}: {final.error}")
            return 2
        got = pick(client.derivatives(case.id), args.derivative, args.method)
        if args.baseline_case:
            ref = pick(client.derivatives(args.baseline_case), args.derivative,
                       args.method)
            if ref is None:
                print(f"{args.baseline_case} has no {args.derivative} "
                      f"({args.method})")
                return 2
            expected = ref.value
        else:
            expected = args.expected
    except DynderivError as e:
        print(f"dynderiv: {e}")
        return 3
    if got is None:
        print(f"{case.id} has no {args.derivative} ({args.method})")
        return 2
    allowed = max(args.tolerance * abs(expected), args.absolute_tolerance)
    moved = abs(got.value - expected)
    verdict = "OK" if moved <= allowed else "MOVED"
    print(f"{verdict}: {args.derivative} ({args.method}) of {case.id} = "
          f"{got.value:.6g} +- {got.std_error:.2g}, reference "
          f"{expected:.6g}, difference {moved:.3g} (allowed {allowed:.3g}); "
          f"spec {final.spec_hash[:12]}, "
          f"{'from the database' if case.existing else 'computed now'}")
    return 0 if moved <= allowed else 1


if __name__ == "__main__":
    sys.exit(main())
