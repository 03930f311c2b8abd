#!/usr/bin/env bash
# The quick lane, to run while working: builds, then runs the tests labelled
# "unit" (in process: math, scene, text, render, encode, lint, sheet, core),
# under a minute on two cores. scripts/test.sh runs everything.
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$root/scripts/build.sh"
cd "$build_dir"
ctest --output-on-failure -j"$(nproc)" -L unit
