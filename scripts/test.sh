#!/usr/bin/env bash
# Sets up a fresh machine, builds, and runs every test (ctest).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cd "${CGEM_BUILD_DIR:-$root/build}"
# The system tests start daemons as root: scripts/test-system.sh runs them.
ctest --output-on-failure -j"$(nproc)" -LE system
