#!/usr/bin/env bash
# Installs the dependencies, configures, builds (warnings are errors) and runs
# every test that fits CI; prints the ctest summary and exits non-zero on any
# failure. DYNDERIV_PRESET picks another preset (e.g. debug for ASan+UBSan).
set -euo pipefail
cd "$(dirname "$0")/.."

./deploy/install-deps.sh

preset="${DYNDERIV_PRESET:-ci}"
jobs="$(nproc)"
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$jobs"
# install-deps put Slurm here: its e2e test must run, not skip.
export DYNDERIV_REQUIRE_SLURM=1
# ctest already runs one test per core; OpenMP threads inside each would
# only oversubscribe them. (The thread-independence test sets its own.)
OMP_NUM_THREADS=1 ctest --preset "$preset" -j "$jobs"
