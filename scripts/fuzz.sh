#!/usr/bin/env bash
# Fuzzes with libFuzzer under ASan + UBSan (float-cast-overflow included):
#   fuzz_scene  - scene bytes through the reader, value graph, templates,
#                 evaluator, work budget and label placement; seeded from scenes/ and the kept
#                 regression inputs in tests/fuzz/corpus/;
#   fuzz_markup - label text through the ${...} templates, markup, size bound
#                 and typesetter; seeded from the lesson's label texts.
# Usage: scripts/fuzz.sh [SECONDS]   (default 60, split between the two).
# Crashes land in build-fuzz/crashes/; keep each, once fixed, in tests/fuzz/corpus/.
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
cmake --build "$build" -j"$(nproc)" --target fuzz_scene fuzz_markup
half=$(( seconds / 2 > 0 ? seconds / 2 : 1 ))
mkdir -p "$build/crashes"
corpus="$build/corpus"
mkdir -p "$corpus"
cp "$root"/scenes/*.yaml "$root"/tests/fuzz/corpus/*.yaml "$corpus"/
# Within the work budget a scene cannot ask for much; the RSS limit catches any that still does.
"$build/fuzz_scene" "$corpus" -max_total_time="$half" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/crashes/scene-" -print_final_stats=1
# The markup target starts from every quoted text in the lesson's scenes.
markup="$build/corpus-markup"
mkdir -p "$markup"
grep -ho '"[^"]*"' "$root"/scenes/*.yaml | sort -u | awk '{ print > ("'"$markup"'/text-" NR) }'
cp "$root"/tests/fuzz/markup-corpus/* "$markup"/
"$build/fuzz_markup" "$markup" -max_total_time="$half" -max_len=512 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/crashes/markup-" -print_final_stats=1
