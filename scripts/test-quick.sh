#!/usr/bin/env bash
# The quick lane, to run while working: builds, then runs the tests labelled
# "unit" (in process: math, scene, text, render, encode, lint, sheet, core),
# under a minute on two cores. scripts/test.sh runs everything.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
cd "${CGEM_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j"$(nproc)" -L unit
