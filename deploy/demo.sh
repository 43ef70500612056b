#!/usr/bin/env bash
# The main job end to end, locally (the daemon arrives in a later stage):
# installs the dependencies, builds the CLI, prints the engineering
# estimates of cases/demo.json (the Army-Navy Spinner Rocket, 5 calibers,
# Mach 2.5, forced pitch about 3 calibers on a coarse grid), runs it —
# steady start, BDF2 dual time stepping, identification after every cycle,
# auto-termination — and identifies the written history again with
# `dynderiv identify`, which must give the same derivatives.
set -euo pipefail
cd "$(dirname "$0")/.."

./deploy/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target dynderiv -j "$(nproc)"
cli=build/release/client/dynderiv
out=build/demo

echo
echo "== Grid of the ANSR 9-caliber validation case (Plot3D and VTK in $out/grid)"
"$cli" grid cases/ansr/ansr_9cal_cg5.32_pitch.json --out "$out/grid" --quality
"$cli" grid cases/ansr/ansr_9cal_cg5.32_pitch.json --out "$out/grid" --format vtk >/dev/null

echo
echo "== Engineering estimates for cases/demo.json"
"$cli" estimate cases/demo.json

echo
echo "== dynderiv run cases/demo.json (history, checkpoint and result in $out/run)"
"$cli" run cases/demo.json --out "$out/run" --progress-every 8 > "$out/result.json"
python3 - "$out/result.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"\n{r['case']}: {r['cycles']} cycles, {r['steps']} steps, "
      f"converged {r['converged']}, {r['cells']} cells")
print(f"{'derivative':22} {'method':11} {'value':>12} {'std_error':>11}")
for d in r["derivatives"]:
    print(f"{d['name']:22} {d['method']:11} {d['value']:12.5f} {d['std_error']:11.2e}")
for e in r["estimates"]:
    for d in e["derivatives"]:
        if d["name"] in ("Cm_alpha", "Cm_q_plus_alphadot"):
            print(f"{d['name']:22} {e['theory']:11} {d['value']:12.5f}")
for w in r["warnings"]:
    print("warning:", w)
PY

echo
echo "== The written history, identified again (dynderiv identify)"
"$cli" identify --history "$out/run/history.csv" --motion pitch --k 0.1 \
  --amplitude-deg 1 --mean-deg 0 --methods integral,regression
