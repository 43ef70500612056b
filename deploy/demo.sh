#!/usr/bin/env bash
# The main job end to end, until the daemon and the flow solver land:
# installs the dependencies, builds the CLI, and identifies the derivatives
# of the two bundled histories (cases/histories/) — a forced pitching flat
# plate at Mach 2 and a free pitch vibration — printing them beside the
# values the histories were built from.
set -euo pipefail
cd "$(dirname "$0")/.."

./deploy/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target dynderiv -j "$(nproc)"
cli=build/release/client/dynderiv

echo
echo "== Forced pitch: flat plate, M = 2, pivot at quarter chord, k = 0.1"
grep '^# Theory' cases/histories/flat_plate_m2_pitch.csv
"$cli" identify --history cases/histories/flat_plate_m2_pitch.csv --motion pitch

echo
echo "== Free vibration: I* = 40, c* = 0 (same, per L/2V, as JSON)"
grep '^# Truth' cases/histories/blunt_cone_free.csv
"$cli" identify --history cases/histories/blunt_cone_free.csv --motion free \
  --inertia 40 --damping 0 --normalization L/2V --json
