#!/usr/bin/env bash
# Compares cgem's anti-aliasing modes for cost and for edge quality, in one run.
#   quality: each mode's still against a 16x supersampled reference (the same
#            frame at 4x the size with one sample, box-filtered down 4x4),
#            PSNR and SSIM (ffmpeg's filters) over the whole frame and over
#            crops; the crops, zoomed 4x side by side (reference, then each
#            mode), go to OUT/ to look at.
#   cost:    ms per frame for drawing plus the anti-aliasing pass
#            (`render --timings`, video to /dev/null) and the whole render's wall.
# Usage: scripts/studies/aa-study.sh [OUT_DIR]   (default: out/aa-study)
# Each item is SCENE@TIME:CROP, CROP = x,y,w,h in the 1280x720 frame (crops
# chosen on edges: thin axes, an arc over a translucent sector, labels, a cube).
. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
cgem="$build_dir/cgem"
[ -x "$cgem" ] || "$root/scripts/build.sh"
out="${1:-$root/out/aa-study}"
mkdir -p "$out"
command -v ffmpeg >/dev/null || { echo "aa-study: needs the ffmpeg program (apt-get install ffmpeg)" >&2; exit 1; }

items=(
  "cone-sweep@3:700,90,100,80"
  "cone-sweep@3:880,520,100,80"
  "cone-sweep@3:560,360,100,40"
  "axes-images@4:560,240,160,120"
  "non-unit-axis@6:400,300,160,120"
  "perpendicular-rotation@8:560,300,160,120"
)
# llvmpipe offers 4 samples only: 2 and 8 are given 4 (`render --timings` says so).
modes=("msaa:--aa msaa" "msaa2:--aa msaa --samples 2" "fxaa:--aa fxaa" "none:--aa none")

metric() {  # A B [CROP] -> "PSNR SSIM"
  local f="[0][1]"
  [ -n "${3:-}" ] && { IFS=, read -r x y w h <<<"$3"; f="[0]crop=$w:$h:$x:$y[a];[1]crop=$w:$h:$x:$y[b];[a][b]"; }
  local p s
  p=$(ffmpeg -hide_banner -i "$1" -i "$2" -lavfi "${f}psnr" -f null - 2>&1 | sed -n 's/.*average:\([0-9.inf]*\).*/\1/p')
  s=$(ffmpeg -hide_banner -i "$1" -i "$2" -lavfi "${f}ssim" -f null - 2>&1 | sed -n 's/.*All:\([0-9.]*\).*/\1/p')
  echo "$p $s"
}

printf "%-34s %-6s %9s %8s %10s %8s\n" "frame:crop" "mode" "PSNR dB" "SSIM" "crop PSNR" "SSIM"
for item in "${items[@]}"; do
  at="${item%%:*}"; crop="${item#*:}"; scene="${at%@*}"; t="${at#*@}"
  tag="$scene-$t-${crop//,/x}"
  ref="$out/$scene-$t-ref.png"
  if [ ! -f "$ref" ]; then
    "$cgem" still "$root/scenes/$scene.yaml" -t "$t" --size 5120x2880 --aa none -o "$out/$scene-$t-4x.png" 2>/dev/null
    ffmpeg -v error -y -i "$out/$scene-$t-4x.png" -vf scale=1280:720:flags=area "$ref"
    rm -f "$out/$scene-$t-4x.png"
  fi
  zoom=()
  for m in "${modes[@]}"; do
    name="${m%%:*}"; opts="${m#*:}"
    img="$out/$scene-$t-$name.png"
    [ -f "$img" ] || "$cgem" still "$root/scenes/$scene.yaml" -t "$t" --size 1280x720 $opts -o "$img" 2>/dev/null
    read -r p s <<<"$(metric "$img" "$ref")"
    read -r cp cs <<<"$(metric "$img" "$ref" "$crop")"
    printf "%-34s %-6s %9s %8s %10s %8s\n" "$scene@$t:$crop" "$name" "$p" "$s" "$cp" "$cs"
    zoom+=("$img")
  done
  IFS=, read -r x y w h <<<"$crop"
  inputs=(-i "$ref"); filter=""; n=1
  for z in "${zoom[@]}"; do inputs+=(-i "$z"); n=$((n + 1)); done
  for i in $(seq 0 $((n - 1))); do filter+="[$i]crop=$w:$h:$x:$y,scale=iw*4:ih*4:flags=neighbor[c$i];"; done
  for i in $(seq 0 $((n - 1))); do filter+="[c$i]"; done
  ffmpeg -v error -y "${inputs[@]}" -filter_complex "${filter}hstack=$n" "$out/crops-$tag.png"
done
echo "crops (reference, ${modes[*]%%:*}): $out/crops-*.png"

echo
echo "cost, cone-sweep 1280x720 (ms per drawn frame; wall for the whole render to y4m on /dev/null):"
for m in "${modes[@]}"; do
  name="${m%%:*}"; opts="${m#*:}"
  "$cgem" render "$root/scenes/cone-sweep.yaml" --size 1280x720 $opts --timings -o - 2>&1 >/dev/null |
    awk -v n="$name" '$1 == "anti-aliasing:" {$1 = ""; a = $0} $1 == "draw" {d = $2} $1 == "antialias" {r = $2}
      $1 == "wall" {w = substr($4, 2)}
      END {printf "  %-6s draw %6.2f  aa pass %5.2f  sum %6.2f ms   wall %5.2f s  (%s)\n", n, d, r, d + r, w, a}'
done
