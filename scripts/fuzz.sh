#!/usr/bin/env bash
# Fuzzes the scene reader, value graph, markup/templates and evaluator with
# libFuzzer under ASan + UBSan (float-cast-overflow included), seeded from
# scenes/ and the kept regression inputs in tests/fuzz/corpus/.
# Usage: scripts/fuzz.sh [SECONDS]   (default 60). Crashes land in build-fuzz/crashes/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="$root/build-fuzz"
if ! command -v clang++ >/dev/null; then
  sudo_cmd=(); [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev
fi
flags="-fsanitize=fuzzer-no-link,address,undefined -fsanitize=float-cast-overflow -fno-sanitize-recover=all -g -O1"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCGEM_BUILD_TESTS=OFF -DCGEM_FUZZ=ON -DCMAKE_CXX_FLAGS="$flags" >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_scene
corpus="$build/corpus"
mkdir -p "$corpus" "$build/crashes"
cp "$root"/scenes/*.yaml "$corpus"/
[ -d "$root/tests/fuzz/corpus" ] && cp "$root"/tests/fuzz/corpus/* "$corpus"/ 2>/dev/null || true
# A scene is small; aliases that fan out are bounded by the RSS limit (see issue notes).
"$build/fuzz_scene" "$corpus" -max_total_time="$seconds" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/crashes/" -print_final_stats=1
