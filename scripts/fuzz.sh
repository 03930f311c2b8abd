#!/usr/bin/env bash
# Fuzzes with libFuzzer under ASan + UBSan (float-cast-overflow included):
#   fuzz_scene    - scene bytes through the reader, value graph, templates,
#                   evaluator, work budget and label placement; seeded from
#                   scenes/ and tests/fuzz/corpus/;
#   fuzz_markup   - label text through the ${...} templates, markup, size bound
#                   and typesetter; seeded from the lesson's label texts and
#                   tests/fuzz/markup-corpus/;
#   fuzz_math     - bytes as TeX math through parseTex (a math list within
#                   the limits or a MathSyntaxError inside the input);
#                   seeded from tests/fuzz/math-corpus/;
#   fuzz_manifest - bytes as out/manifest.json (build and build --check read
#                   it); seeded from tests/fuzz/manifest-corpus/;
#   fuzz_concat   - bytes as a part given to concat (first byte: .mp4, .webm
#                   or .avi); seeded from tests/fuzz/concat-corpus/.
# tests/fuzz/merged/TARGET/ holds the -merge=1 minimisation of longer runs,
# so a short run in CI starts from the coverage they reached. Usage:
#   scripts/fuzz.sh [SECONDS]          fuzz, SECONDS (default 120) split between the five
#   scripts/fuzz.sh --merge SECONDS    fuzz each for SECONDS, then merge all it reached
#                                      into tests/fuzz/merged/ (commit that)
# Crashes land in build-fuzz/crashes/; keep each, once fixed, under a name
# that says what it was in the target's seed folder (tests/fuzz/corpus/ etc.).
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
merge=0
if [ "${1:-}" = "--merge" ]; then merge=1; shift; fi
seconds="${1:-120}"
build="$root/build-fuzz"
need clang++ clang libclang-rt-14-dev
flags="-fsanitize=fuzzer-no-link,address,undefined -fsanitize=float-cast-overflow -fno-sanitize-recover=all -g -O1"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCGEM_BUILD_TESTS=OFF -DCGEM_FUZZ=ON -DCMAKE_CXX_FLAGS="$flags" >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_scene fuzz_markup fuzz_math fuzz_manifest fuzz_concat
each=$(( merge ? seconds : (seconds / 5 > 0 ? seconds / 5 : 1) ))
mkdir -p "$build/crashes"

# fuzz TARGET MAX_LEN [SEED...]: runs from the target's merged corpus
# (tests/fuzz/merged/TARGET) and the seeds (the named regression inputs
# among them) in a scratch folder: new finds go there, not into the
# repository, unless --merge folds them into the merged corpus.
fuzz() {
  local target="$1" max_len="$2"; shift 2
  local kept="$root/tests/fuzz/merged/$target" work="$build/corpus-$target"
  mkdir -p "$kept"
  rm -rf "$work"; mkdir -p "$work"
  for seed in "$kept"/* "$@"; do [ -f "$seed" ] && cp "$seed" "$work"/; done
  # Within the work budget an input cannot ask for much; the RSS limit catches any that still does.
  "$build/$target" "$work" -max_total_time="$each" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$build/crashes/$target-" -print_final_stats=1
  if [ "$merge" = 1 ]; then
    local merged="$build/merged-$target"
    rm -rf "$merged"; mkdir -p "$merged"
    "$build/$target" -merge=1 "$merged" "$work" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048
    rm -rf "$kept"; mkdir -p "$kept"
    cp "$merged"/* "$kept"/
    echo "$target: merged corpus now $(ls "$kept" | wc -l) inputs, $(du -sk "$kept" | cut -f1) KiB"
  fi
}

fuzz fuzz_scene 8192 "$root"/scenes/*.yaml "$root"/tests/fuzz/corpus/*
# The markup target also starts from every quoted text in the lesson's scenes.
texts="$build/lesson-texts"
rm -rf "$texts"; mkdir -p "$texts"
grep -ho '"[^"]*"' "$root"/scenes/*.yaml | sort -u | awk '{ print > ("'"$texts"'/text-" NR) }'
fuzz fuzz_markup 512 "$texts"/* "$root"/tests/fuzz/markup-corpus/*
fuzz fuzz_math 2048 "$root"/tests/fuzz/math-corpus/*
fuzz fuzz_manifest 16384 "$root"/tests/fuzz/manifest-corpus/*
fuzz fuzz_concat 16384 "$root"/tests/fuzz/concat-corpus/*
