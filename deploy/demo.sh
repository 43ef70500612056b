#!/usr/bin/env bash
# The main job end to end, as a user sees it: installs the dependencies,
# builds dynderivd and the dynderiv CLI, prints the engineering estimates of
# cases/demo.json (the Army-Navy Spinner Rocket, 5 calibers, Mach 2.5,
# forced pitch about 3 calibers on a coarse grid), starts the daemon with
# its SQLite store in a fresh state directory, submits the case, watches it
# run (steady start, BDF2 dual time stepping, identification after every
# cycle, auto-termination), prints the stored derivatives with their
# provenance, finds them again in the derivative database, prints the web
# report's address and stops the daemon with SIGTERM (a drain);
# DYNDERIV_DEMO_KEEP=1 leaves it running to browse the report.
set -euo pipefail
cd "$(dirname "$0")/.."

./deploy/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target dynderiv dynderivd -j "$(nproc)"
cli=build/release/client/dynderiv
daemon=build/release/server/dynderivd
state=build/demo/daemon
port="${DYNDERIV_DEMO_PORT:-50151}"
http_port="${DYNDERIV_DEMO_HTTP_PORT:-8151}"
export DYNDERIV_SERVER="127.0.0.1:$port"

echo
echo "== Engineering estimates for cases/demo.json"
"$cli" estimate cases/demo.json

echo
echo "== Starting dynderivd (store and checkpoints in $state)"
rm -rf "$state"
mkdir -p "$state"
"$daemon" --listen "$DYNDERIV_SERVER" --http "127.0.0.1:$http_port" \
  --db "$state/dynderiv.db" --data-dir "$state" --workers 1 \
  --threads-per-case "$(nproc)" 2> "$state/dynderivd.log" &
daemon_pid=$!
trap 'kill -TERM $daemon_pid 2>/dev/null || true; wait $daemon_pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do
  "$cli" health >/dev/null 2>&1 && break
  sleep 0.2
done
"$cli" health

echo
echo "== dynderiv submit cases/demo.json --wait (progress on stderr)"
"$cli" submit cases/demo.json --tag demo --wait

echo
echo "== The derivative database: pitch damping of ANSR cases at Mach 2.4-2.6"
"$cli" query --family OGIVE_CYLINDER --mach 2.4:2.6 \
  --name Cm_q_plus_alphadot --name Cm_alpha

echo
echo "== Cases in the store"
"$cli" list
echo
echo "Web report: http://127.0.0.1:$http_port/  (case page: http://127.0.0.1:$http_port/case.html?id=c-000001)"
echo "Daemon log: $state/dynderivd.log"
if [ "${DYNDERIV_DEMO_KEEP:-0}" = 1 ]; then
  trap - EXIT
  echo "dynderivd keeps running (pid $daemon_pid) for the web report; stop it with: kill -TERM $daemon_pid"
  exit 0
fi
# From a terminal the report stays up until the user is done with it;
# otherwise (CI, a pipe) the demo stops here, and says how to keep it.
if [ -t 0 ] && [ -t 1 ]; then
  echo
  read -r -p "The web report is up. Press Enter to stop dynderivd... " _ || true
else
  echo "(not a terminal: stopping now; DYNDERIV_DEMO_KEEP=1 keeps the daemon and its report running)"
fi

echo
echo "== Stopping dynderivd (SIGTERM drains: checkpoint, requeue, exit 0)"
kill -TERM "$daemon_pid"
wait "$daemon_pid"
trap - EXIT
tail -n 3 "$state/dynderivd.log"
