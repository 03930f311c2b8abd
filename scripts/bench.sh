#!/usr/bin/env bash
# Measures where a render's time goes, on this machine, in one run, and prints
# figures and ratios (the machine is shared and noisy: compare ratios, not
# absolute numbers across runs).
#   evaluate only   cgem check            (scene evaluation, no GL)
#   render          cgem render -o -      (GL + readback + RGB->YUV, y4m to /dev/null)
#   render+encode   cgem render -o x.mp4  (the above plus libx264)
# Usage: scripts/bench.sh [SCENE]   (at the scene's own size and frame rate)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cgem="${CGEM_BUILD_DIR:-$root/build}/cgem"
[ -x "$cgem" ] || "$root/scripts/build.sh"
scene="${1:-$root/scenes/cone-sweep.yaml}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

now() { date +%s.%N; }
frames=$("$cgem" check "$scene" | sed -n 's/.* \([0-9]*\) frames.*/\1/p')

t0=$(now); "$cgem" check "$scene" >/dev/null; t1=$(now)
"$cgem" render "$scene" -o - 2>/dev/null >/dev/null; t2=$(now)
"$cgem" render "$scene" -o "$tmp/x.mp4" 2>/dev/null; t3=$(now)

awk -v f="$frames" -v name="$(basename "$scene")" -v t0="$t0" -v t1="$t1" -v t2="$t2" -v t3="$t3" '
BEGIN {
  e = t1 - t0; r = t2 - t1; x = t3 - t2
  printf "%s: %d frames\n", name, f
  printf "evaluate only : %7.3f s  %8.1f fps\n", e, f / e
  printf "render        : %7.3f s  %8.1f fps\n", r, f / r
  printf "render+encode : %7.3f s  %8.1f fps\n", x, f / x
  printf "encode share of render+encode: %.0f%%   evaluate share: %.1f%%\n", 100 * (x - r) / x, 100 * e / x
}'
