#!/usr/bin/env bash
# Installs what dynderiv's build, tests and demo need on Debian 12.
# Idempotent: packages already present are skipped, and `apt-get update` runs
# at most once, only when something is missing, so a second run takes seconds.
# Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git ca-certificates
  # gRPC / protobuf (C++ libraries, protoc, grpc_cpp_plugin, grpc_python_plugin)
  libgrpc++-dev libgrpc-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  libabsl-dev
  # numerics, storage, JSON, CLI, HTTP
  libeigen3-dev libsqlite3-dev sqlite3 nlohmann-json3-dev libcli11-dev libcpp-httplib-dev
  libssl-dev zlib1g-dev
  # multi-block grids in CGNS files (solver/grid/cgns_file.h)
  libcgns-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the Python package (client/python): its venv install, to_dataframe(),
  # and the example notebook run headless
  python3 python3-grpcio python3-protobuf python3-venv
  python3-pandas python3-matplotlib python3-tqdm
  python3-nbclient python3-nbformat python3-ipykernel
  # shell completion tests
  zsh
  # TLS certificates for the daemon tests
  openssl
  # the Slurm executor's tests: a one-node cluster on loopback
  # (deploy/slurm/cluster.sh), with accounting (slurmdbd on a MariaDB
  # server of its own) so that sacct works as on a real cluster
  munge slurmctld slurmd slurm-client slurmdbd mariadb-server
  # the web report: Chart.js, and Chromium for its browser tests
  libjs-chart.js chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# playwright-core (npm) drives Chromium in tests/browser. Node comes from
# Debian (nodejs, npm) unless the machine has one already.
install_browser_driver() {
  local dir
  dir="$(cd "$(dirname "$0")/.." && pwd)/tests/browser"
  if [ ! -d "$dir/node_modules/playwright-core" ]; then
    echo "install-deps: npm ci in tests/browser"
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  fi
}
if ! command -v npm >/dev/null 2>&1; then missing+=(nodejs npm); fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  install_browser_driver
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: missing packages (${missing[*]}) and not root; run as root" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
install_browser_driver
