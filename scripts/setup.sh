#!/usr/bin/env bash
# Installs the Debian packages PhEagle needs (only those missing), then
# configures and builds. Usage: scripts/setup.sh [build-dir] [extra cmake args...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
shift || true

mapfile -t wanted < <(grep -v '^#' "$root/scripts/packages.txt" | sed '/^$/d')
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The DIS interop test's independent peer (tests/net/dis_open_dis_test.cpp):
# open-dis from npm. Node comes with packages.txt (nodejs); Debian's npm is
# asked for only when no npm exists (a Node from elsewhere brings its own,
# and Debian's would conflict with it). Quiet, idempotent, never fatal: the
# test skips with its reason when the package is absent.
if command -v node >/dev/null 2>&1 && ! command -v npm >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends npm >/dev/null 2>&1 ||
    echo "setup: npm could not be installed (DIS interop test will skip)"
fi
if command -v npm >/dev/null 2>&1 && [ ! -f "$root/tests/net/node/node_modules/open-dis/package.json" ]; then
  npm install --prefix "$root/tests/net/node" --no-audit --no-fund --silent >/dev/null 2>&1 ||
    echo "setup: npm could not install open-dis (DIS interop test will skip)"
fi

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
