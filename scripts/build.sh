#!/usr/bin/env bash
# Configures and builds cgem (Release) into build/. Usage: scripts/build.sh [extra cmake args]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CGEM_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCGEM_WERROR=ON "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
