#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs every test (ctest).
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
install_deps
"$root/scripts/build.sh"
cd "$build_dir"
# The system tests start daemons as root: scripts/test-system.sh runs them.
ctest --output-on-failure -j"$(nproc)" -LE system
