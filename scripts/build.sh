#!/usr/bin/env bash
# Configures and builds cgem (Release) into build/. Usage: scripts/build.sh [extra cmake args]
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
build="$build_dir"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCGEM_WERROR=ON "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
