#!/usr/bin/env python3
"""Writes tests/fuzz/case_spec.dict, the libFuzzer dictionary of
case_spec_fuzz: every CaseSpec field name (as a JSON key) and enum value
(as a JSON string) of proto/dynderiv/v1/case.proto, plus JSON's own
tokens. Run it after the proto changes:

    python3 tests/fuzz/make_case_spec_dict.py
"""
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    proto = (ROOT / "proto/dynderiv/v1/case.proto").read_text()
    proto = re.sub(r"//.*", "", proto)
    fields = sorted(set(re.findall(
        r"^\s*(?:optional\s+|repeated\s+)?[\w.<>, ]+?\s+([a-z]\w*)\s*=\s*\d+\s*;",
        proto, re.M)))
    values = sorted(set(re.findall(r"^\s*([A-Z][A-Z0-9_]+)\s*=\s*\d+\s*;",
                                   proto, re.M)))
    lines = ["# libFuzzer dictionary for case_spec_fuzz: the CaseSpec JSON field",
             "# names and enum values, written by make_case_spec_dict.py from",
             "# proto/dynderiv/v1/case.proto (run it again when the proto changes)."]
    lines += [f'"\\"{f}\\":"' for f in fields]
    lines += [f'"\\"{v}\\""' for v in values]
    lines += ['"{"', '"}"', '"["', '"]"', '"true"', '"false"', '"null"',
              '"1e308"', '"-0"', '"NaN"', '"Infinity"']
    (ROOT / "tests/fuzz/case_spec.dict").write_text("\n".join(lines) + "\n")
    print(f"{len(fields)} field names, {len(values)} enum values")


if __name__ == "__main__":
    main()
