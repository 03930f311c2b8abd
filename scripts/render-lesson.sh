#!/usr/bin/env bash
# Sets up a fresh machine, builds, and renders every animation scene in
# scenes/ into out/<name>.mp4 at the scene's own size and frame rate.
# Extra arguments go to every `cgem render` (e.g. -q l for a quick pass).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cgem="${CGEM_BUILD_DIR:-$root/build}/cgem"
mkdir -p "$root/out"
shopt -s nullglob
scenes=("$root"/scenes/*.yaml)
[ ${#scenes[@]} -gt 0 ] || { echo "render-lesson: no scenes in $root/scenes" >&2; exit 1; }
for scene in "${scenes[@]}"; do
  name="$(basename "$scene" .yaml)"
  "$cgem" render "$scene" -o "$root/out/$name.mp4" "$@"
done
echo "render-lesson: ${#scenes[@]} scene(s) rendered into $root/out/"
