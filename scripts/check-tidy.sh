#!/usr/bin/env bash
# clang-tidy over src/ with .clang-tidy (bugprone, performance, cognitive
# complexity <= 40), as a ratchet: every finding is compared with
# tests/tidy-baseline.txt, the known ones being worked off. A new finding
# fails (fix it, or NOLINT it saying why); a baseline entry that is gone
# fails too, so the baseline only ever shrinks (rewrite it with --update).
# Usage: scripts/check-tidy.sh [--update]     (about 3 minutes on 2 cores)
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
build="${CGEM_TIDY_BUILD_DIR:-$root/build-tidy}"
baseline="$root/tests/tidy-baseline.txt"
need run-clang-tidy-14 clang-tidy-14 >/dev/null
# The compile commands only (and the generated headers the sources include).
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
raw="$(mktemp)" found="$(mktemp)"
trap 'rm -f "$raw" "$found"' EXIT
run-clang-tidy-14 -p "$build" -quiet -j "$(nproc)" "$root/src/" > "$raw" 2>/dev/null || true
# One line per distinct finding (a header's is reported once per source that
# includes it), without line numbers or counts that move with every edit:
#   FILE [CHECK] MESSAGE   with the numbers in MESSAGE as N.
sed 's/\x1b\[[0-9;]*m//g' "$raw" |
  sed -n "s|^$root/\(src/[^:]*\):\([0-9]*\):[0-9]*: warning: \(.*\) \[\([a-z.-]*\)\]\$|\1:\2 [\4] \3|p" |
  sort -u |
  awk '{ file = $1; sub(/:[0-9]+$/, "", file); $1 = ""; msg = substr($0, 2); gsub(/[0-9]+/, "N", msg); print file " " msg }' |
  sort | uniq -c | sed 's/^ *//' > "$found"
if [ "${1:-}" = "--update" ]; then
  { echo "# What scripts/check-tidy.sh finds today and is being worked off: COUNT FILE [CHECK] MESSAGE."
    echo "# Only ever shorter: fix one, then scripts/check-tidy.sh --update."
    cat "$found"; } > "$baseline"
  echo "check-tidy: wrote $baseline ($(wc -l < "$found") findings)"
  exit 0
fi
if diff <(grep -v '^#' "$baseline") "$found" > "$raw.diff"; then
  rm -f "$raw.diff"
  echo "check-tidy: $(awk '{n += $1} END {print n + 0}' "$found") findings, all in the baseline (none new)"
  exit 0
fi
echo "check-tidy: the findings differ from $baseline (< baseline, > now):"
cat "$raw.diff"
rm -f "$raw.diff"
echo "A new finding: fix it, or NOLINT(check) it with the reason. One gone: scripts/check-tidy.sh --update."
exit 1
