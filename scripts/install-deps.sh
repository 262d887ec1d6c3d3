#!/usr/bin/env bash
# Installs the Debian packages that building and testing RLW needs, when they are missing
# (ccache and mold only speed the build up: CMake uses them when they are there; clang and its
# runtime build the sanitizer build and the fuzz target, `cmake --workflow --preset debug`;
# chromium-headless-shell opens the conformance HTML report in a test of the release build, about
# 290 MB installed, 31 s here with apt's lists fresh).
# Idempotent, and silent when everything is already there. Needs root (or sudo) only when
# something must be installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libasio-dev libfmt-dev libssl-dev
  libprotobuf-dev protobuf-compiler
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
  libpng-dev
  ccache mold
  chromium-headless-shell
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then
  sudo_cmd=()
elif command -v sudo >/dev/null 2>&1; then
  sudo_cmd=(sudo)
else
  echo "install-deps: missing packages (${missing[*]}) and not root; run this script as root" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq >/dev/null
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
