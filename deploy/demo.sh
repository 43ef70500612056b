#!/usr/bin/env bash
# The main job end to end, until the daemon and the unsteady runner land:
# installs the dependencies, builds the CLI, generates the grid of the
# Army-Navy Spinner Rocket case (Plot3D and VTK, with its quality report),
# solves a steady sharp cone at Mach 2.5 (Euler, NND, LU-SGS), and
# identifies the derivatives of the two bundled histories
# (cases/histories/) — a forced pitching flat plate at Mach 2 and a free
# pitch vibration — printing them beside the values they were built from.
set -euo pipefail
cd "$(dirname "$0")/.."

./deploy/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target dynderiv -j "$(nproc)"
cli=build/release/client/dynderiv

echo
echo "== Grid: ANSR 9 calibers, M = 2.5 (build/demo/grid: grid.xyz, then grid.vts for ParaView)"
"$cli" grid cases/ansr_9cal_pitch_m2.5.json --out build/demo/grid --quality
"$cli" grid cases/ansr_9cal_pitch_m2.5.json --out build/demo/grid --format vtk >/dev/null

echo
echo "== Steady Euler: 10 deg sharp cone, M = 2.5, alpha = 2 deg (flow field in build/demo/cone)"
"$cli" run cases/sharp_cone_10deg_m2.5_steady.json --out build/demo/cone --progress-every 50

echo
echo "== Forced pitch: flat plate, M = 2, pivot at quarter chord, k = 0.1"
grep '^# Theory' cases/histories/flat_plate_m2_pitch.csv
"$cli" identify --history cases/histories/flat_plate_m2_pitch.csv --motion pitch

echo
echo "== Free vibration: I* = 40, c* = 0 (same, per L/2V, as JSON)"
grep '^# Truth' cases/histories/blunt_cone_free.csv
"$cli" identify --history cases/histories/blunt_cone_free.csv --motion free \
  --inertia 40 --damping 0 --normalization L/2V --json
