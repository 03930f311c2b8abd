#!/usr/bin/env bash
# The ThreadSanitizer lane: builds everything with -fsanitize=thread into
# build-tsan/ and runs the tests that start threads or processes: the
# encode pipeline (one thread per output), the render loop's two frames in
# flight and its signal masks (the cli tests run the instrumented cgem), and
# the build's job pool. A report fails the test (halt_on_error, exit 66).
# FFmpeg, Mesa and the other libraries are not instrumented: TSan sees their
# locks (pthreads) but not their insides; tests/tsan.supp names what that
# leaves it unable to tell apart from a race, each with why.
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
install_deps
build="${CGEM_TSAN_BUILD_DIR:-$root/build-tsan}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=thread" >/dev/null
cmake --build "$build" -j"$(nproc)"
cd "$build"
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1 suppressions=$root/tests/tsan.supp"
# What runs threads: the encode layer's tests (its pipeline: a thread per
# output), the job pool, and the command line where signals, two frames in
# flight and several outputs meet. Left out: the full-disk tests (under TSan
# a write to a full tmpfs ends in SIGBUS inside the runtime itself) and the
# signal tests, which assert a stop within 3 s that TSan's slowdown misses.
# setarch -R: without address randomisation, so TSan's fixed shadow layout
# fits on kernels that randomise mmap with more bits than it expects.
setarch "$(uname -m)" -R ctest --output-on-failure -j"$(nproc)" --timeout 900 -LE 'system|slow' \
  -R 'encode\.|JobRunner|cli\.CliBinary\.TwoRenders|cli\.Build\.(TwoBuildsAtOnce|ABuildWaits)|cli\.Parts\.Segments'
