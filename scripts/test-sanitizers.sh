#!/usr/bin/env bash
# Builds everything with AddressSanitizer + UndefinedBehaviorSanitizer
# (float-cast-overflow included, which GCC's -fsanitize=undefined leaves out)
# into build-asan/ and runs the test suite but the whole-lesson scripts
# (label slow: the same code as the cli tests, on the full lesson, which
# scripts/test.sh runs) and the system tests, halting on the first report.
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
install_deps
build="${CGEM_ASAN_BUILD_DIR:-$root/build-asan}"
flags="-fsanitize=address,undefined -fsanitize=float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$build" -j"$(nproc)"
cd "$build"
# Leak checking is off: this lane is for memory errors and undefined behaviour;
# leaks (e.g. in the GL and codec libraries) have not been examined yet.
ASAN_OPTIONS=detect_leaks=0:halt_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --output-on-failure -j"$(nproc)" --timeout 900 -LE 'system|slow'
