#!/usr/bin/env bash
# The system tests (ctest label "system"): the documented Slurm job array on
# a one-node cluster, and render-parallel.sh over ssh, each started by its
# test on localhost (tests/system/). Installs what they need, builds, and
# runs them as root (with sudo when not root): slurmd runs the tasks.
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
install_deps --system
"$root/scripts/build.sh"
cd "$build_dir"
as_root env PATH="$PATH" ctest --output-on-failure -L system
