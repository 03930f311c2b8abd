#!/usr/bin/env bash
# FFmpeg's FATE habit: every lesson scene's frames (and the complete scenes
# of scenes/README.md), rendered small, hashed, and compared with the hashes
# checked in (tests/golden/frame-hashes.txt). A change of any pixel fails
# here, naming the frames; when pictures are meant to change, run
#   scripts/frame-hashes.sh --update
# and commit the new file with the change that explains it.
# The hashes hold for the renderer and encoder they were made with (Mesa's
# llvmpipe JITs for the CPU it runs on, FFmpeg writes the PNGs): on another
# environment the test says so and is skipped (exit 77), never passed.
# Usage: golden_frames_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1" root="$2"
golden="$root/tests/golden/frame-hashes.txt"
expected_env="$(sed -n 's/^# environment: //p' "$golden")"
actual_env="$("$root/scripts/frame-hashes.sh" --environment)"
if [ "$expected_env" != "$actual_env" ]; then
  echo "golden frames: made on '$expected_env', this is '$actual_env': not comparable here (skipped)"
  exit 77
fi
actual="$(mktemp)"
trap 'rm -f "$actual"' EXIT
CGEM_BUILD_DIR="$build" "$root/scripts/frame-hashes.sh" > "$actual"
if ! diff <(grep -v '^#' "$golden") "$actual" > "$actual.diff"; then
  changed="$(grep -c '^[<>]' "$actual.diff" || true)"
  echo "golden frames: $changed lines differ from $golden (< checked in, > now):"
  head -40 "$actual.diff"
  echo "If the pictures are meant to change: scripts/frame-hashes.sh --update, and commit it with the change."
  rm -f "$actual.diff"
  exit 1
fi
rm -f "$actual.diff"
echo "golden frames: $(wc -l < "$actual") frames as checked in"
