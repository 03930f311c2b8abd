#!/usr/bin/env bash
# Prints a hash of every rendered frame of every scene, one line a frame:
#   SCENE FRAME SHA256-OF-THE-PNG
# so two builds (before and after a restructuring) can be compared with diff.
# Frames are rendered small (default 320x180 at 6 fps) to keep it quick; the
# figures' single stills are included. The complete scenes of
# scenes/README.md (yaml blocks starting with "cgem: 1") are rendered too.
# Usage: scripts/frame-hashes.sh [--size WxH] [--fps N] [SCENE ...]   (default: scenes/*.yaml)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cgem="${CGEM_BUILD_DIR:-$root/build}/cgem"
size=320x180 fps=6
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size="$2"; shift 2 ;;
    --fps) fps="$2"; shift 2 ;;
    *) break ;;
  esac
done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
scenes=("$@")
if [ ${#scenes[@]} -eq 0 ]; then
  scenes=("$root"/scenes/*.yaml)
  # The README's complete example scenes.
  awk -v dir="$tmp" '
    /^```yaml/ { inblock = 1; body = ""; next }
    /^```/ && inblock { inblock = 0; if (body ~ /^cgem: 1/) { n++; f = sprintf("%s/readme-example-%02d.yaml", dir, n); printf "%s", body > f; close(f) } next }
    inblock { body = body $0 "\n" }
  ' "$root/scenes/README.md"
  scenes+=("$tmp"/readme-example-*.yaml)
fi
for scene in "${scenes[@]}"; do
  [ -e "$scene" ] || continue
  name="$(basename "$scene" .yaml)"
  rm -rf "$tmp/frames"
  "$cgem" render "$scene" --size "$size" --fps "$fps" -o "$tmp/frames/" 2>/dev/null
  (cd "$tmp/frames" && sha256sum -- *.png) | while read -r hash file; do
    echo "$name ${file%.png} $hash"
  done
done
