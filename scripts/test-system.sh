#!/usr/bin/env bash
# The system tests (ctest label "system"): the documented Slurm job array on
# a one-node cluster, and render-parallel.sh over ssh, each started by its
# test on localhost (tests/system/). Installs what they need, builds, and
# runs them as root (with sudo when not root): slurmd runs the tasks.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh" --system
"$root/scripts/build.sh"
cd "${CGEM_BUILD_DIR:-$root/build}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo --preserve-env=PATH); fi
"${sudo_cmd[@]}" ctest --output-on-failure -L system
