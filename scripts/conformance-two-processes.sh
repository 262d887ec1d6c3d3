#!/usr/bin/env bash
# conformance-two-processes.sh — the whole conformance suite, every check of every profile, against
# the emulated cell in two processes (docs/emulator.md, "A cell in two processes"): `rlw serve
# --sensor-only` and `rlw serve --robot-only` on free loopback ports in lockstep, the trigger a UDP
# datagram between them, and `rlw conformance` against both halves. Exit 0 when every check passes,
# every trigger crossed and both halves stop cleanly; the release workflow's ctest
# `rlw_conformance_two_processes` (the sanitizer build compares the figures with the cell in process:
# Serve.TheWholeSuitePassesAgainstTheCellInTwoProcesses…).
#
#   scripts/conformance-two-processes.sh [RLW]   RLW: the rlw binary (default build/release/cli/rlw)
set -euo pipefail
rlw=${1:-build/release/cli/rlw}
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

# The number after WORDS on the "serving" line of a half's log, once it says it.
port_after() {  # log, words
  for _ in $(seq 600); do
    if grep -q "rlw serve: serving" "$1"; then
      grep "rlw serve: serving" "$1" | sed -E "s/.*$2([0-9]+).*/\1/"
      return 0
    fi
    sleep 0.1
  done
  echo "no 'serving' line in $1:" >&2
  cat "$1" >&2
  return 1
}

"$rlw" serve --cell emulator --sensor-only --time lockstep --sensor-port 0 --world-port 0 --trigger-port 0 \
  2>"$work/sensor-pc.err" >"$work/sensor-pc.out" &
sensor_pc=$!
pids+=("$sensor_pc")
sensor_port=$(port_after "$work/sensor-pc.err" "on sensor port ")
world_port=$(port_after "$work/sensor-pc.err" "world port ")
trigger_port=$(port_after "$work/sensor-pc.err" "trigger port ")

"$rlw" serve --cell emulator --robot-only --time lockstep --robot-port 0 --world "tcp://127.0.0.1:$world_port" \
  --trigger-udp "127.0.0.1:$trigger_port" 2>"$work/robot.err" >"$work/robot.out" &
robot=$!
pids+=("$robot")
robot_port=$(port_after "$work/robot.err" "on robot port ")

status=0
"$rlw" conformance --robot "tcp://127.0.0.1:$robot_port" --sensor "tcp://127.0.0.1:$sensor_port" \
  --json "$work/certificate.json" || status=$?
kill "$robot"
wait "$robot" || status=$?
kill "$sensor_pc"
wait "$sensor_pc" || status=$?
cat "$work/robot.out" "$work/sensor-pc.out"
# A number of a half's summary.
figure() {  # summary, key
  sed -E "s/.*\"$2\":([0-9]+).*/\1/" "$1"
}
sent=$(figure "$work/robot.out" triggers_sent)
received=$(figure "$work/sensor-pc.out" triggers_received)
if [ "$(figure "$work/robot.out" world_steps_failed)" != 0 ] || [ "$(figure "$work/sensor-pc.out" triggers_missing)" != 0 ] ||
   [ "$sent" != "$received" ] || [ "$sent" -lt 10000 ]; then
  echo "a world step failed, a trigger is missing, or the sensor PC received $received of $sent triggers:" >&2
  cat "$work/robot.err" "$work/sensor-pc.err" >&2
  status=1
fi
exit "$status"
