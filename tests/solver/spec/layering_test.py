"""No solver module includes a header of a module above it.

The order is DESIGN.md's (and solver/CMakeLists.txt's): each module may
include itself and the modules listed for it, nothing else under solver/.
Run: layering_test.py SOLVER_DIR
"""
import pathlib
import re
import sys

ALLOWED = {
    "status": set(),
    "numerics": set(),
    "geometry": {"numerics", "status"},
    "grid": {"geometry", "numerics", "status"},
    "flow": {"grid", "geometry", "numerics", "status"},
    "time": {"flow", "grid", "geometry", "numerics", "status"},
    "motion": {"flow", "grid", "geometry", "numerics", "status"},
    "loads": {"flow", "grid", "geometry", "numerics", "status"},
    "ident": {"numerics", "status"},
    "theory": {"geometry", "ident", "numerics", "status"},
}
BELOW_SPEC = set(ALLOWED)
ALLOWED["spec"] = BELOW_SPEC
ALLOWED["run"] = BELOW_SPEC | {"spec"}

INCLUDE = re.compile(r'^\s*#\s*include\s+"solver/([a-z_]+)/')


def main(solver_dir):
    root = pathlib.Path(solver_dir)
    modules = {p.name for p in root.iterdir() if p.is_dir()}
    unknown = modules - set(ALLOWED)
    problems = [f"solver/{m}/ is not in the layering table" for m in sorted(unknown)]
    checked = 0
    for module in sorted(modules & set(ALLOWED)):
        for f in sorted((root / module).glob("*")):
            if f.suffix not in (".h", ".cc"):
                continue
            checked += 1
            for n, line in enumerate(f.read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if m and m.group(1) != module and m.group(1) not in ALLOWED[module]:
                    problems.append(f"{f.relative_to(root.parent)}:{n}: {module} "
                                    f"includes solver/{m.group(1)}/ (above it)")
    if checked < 50:
        problems.append(f"only {checked} files checked under {root}")
    for p in problems:
        print(p)
    print(f"{checked} files checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
