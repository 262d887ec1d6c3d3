#!/usr/bin/env bash
# fuzz-protocol.sh — the libFuzzer target of the RLW wire protocol (fuzz/protocol_fuzz.cpp;
# docs/protocol.md, "Fuzzing"): builds it with clang into build/fuzz (every target instrumented,
# ASan and UBSan) and runs it for a bounded time on the seed corpus fuzz/corpus/protocol.
#
#   scripts/fuzz-protocol.sh [SECONDS]   fuzz for SECONDS (default 60); exit 1 when it finds a crash,
#                                        a leak or a hang (the input is kept in build/fuzz/)
#   scripts/fuzz-protocol.sh --record    record the seed corpus anew from real sessions: the
#                                        conformance suite against `rlw serve --record-dir`, and the
#                                        remote tests' sessions; needs build/release (cmake --preset
#                                        release && cmake --build --preset release)
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/fuzz
corpus=fuzz/corpus/protocol
compiler=${RLW_FUZZ_CXX:-clang++-14}

configure_and_build() {
  # The preset `fuzz` (CMakePresets.json): the same build tree as `cmake --workflow --preset fuzz`.
  cmake --preset fuzz -DCMAKE_CXX_COMPILER="$compiler" >/dev/null
  cmake --build --preset fuzz
}

# The first byte of a seed is the harness's setting: 0 the robot's port, 2 the sensor's.
seed_from() {  # recorded file, setting byte (octal), output
  { printf "\\$2"; head -c 4000 "$1"; } >"$3"
}

if [ "${1:-}" = "--record" ]; then
  configure_and_build
  work=$(mktemp -d)
  trap 'kill "${server:-0}" 2>/dev/null || true; rm -rf "$work"' EXIT
  mkdir -p "$work/sessions" "$work/seeds"
  build/release/cli/rlw serve --cell emulator --time lockstep --robot-port 0 --sensor-port 0 \
    --record-dir "$work/sessions" 2>"$work/serve.err" >/dev/null &
  server=$!
  for _ in $(seq 100); do grep -q "sensor port" "$work/serve.err" && break; sleep 0.1; done
  robot_port=$(sed -n 's/.*on robot port \([0-9]*\) and sensor port \([0-9]*\).*/\1/p' "$work/serve.err")
  sensor_port=$(sed -n 's/.*on robot port \([0-9]*\) and sensor port \([0-9]*\).*/\2/p' "$work/serve.err")
  build/release/cli/rlw conformance --robot "tcp://127.0.0.1:$robot_port" \
    --sensor "tcp://127.0.0.1:$sensor_port" >/dev/null 2>&1
  kill -TERM "$server"
  wait "$server" || true
  RLW_REMOTE_RECORD_DIR="$work/sessions" build/release/sdk/tests/rlw_remote_tests --gtest_brief=1 \
    --gtest_filter='RemoteInterfaces.*:RemoteFaults.BadFrames*' >/dev/null
  for f in "$work"/sessions/*.bin; do
    [ -s "$f" ] || continue
    case "$f" in *-sensor.bin) setting=002 ;; *) setting=000 ;; esac
    seed_from "$f" "$setting" "$work/seeds/$(basename "$f")"
  done
  rm -rf "$corpus" && mkdir -p "$corpus"
  "$build/fuzz/rlw_protocol_fuzz" -merge=1 -max_len=4096 "$corpus" "$work/seeds" 2>&1 | tail -2
  echo "fuzz-protocol: $(ls "$corpus" | wc -l) seeds in $corpus"
  exit 0
fi

seconds=${1:-60}
configure_and_build
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/fuzz/rlw_protocol_fuzz" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$build/" "$work" "$corpus"
