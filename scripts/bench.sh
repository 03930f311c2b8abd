#!/usr/bin/env bash
# Measures cgem's speed and memory on this machine, in one run, and prints the
# figures and the ratios the performance targets are stated in. The machine is
# shared and noisy: every timing is the median of interleaved runs, and the
# encode floor is measured in the same run on the identical frames, so compare
# ratios, not absolute numbers across runs.
#
#   per size (default 1280x720@30 and 1920x1080@60):
#     stages      ms per frame of each stage (`cgem render --timings`)
#     cgem        wall, CPU and peak RSS of `cgem render SCENE -o x.mp4` (H.264 crf 18, medium)
#     floor       the ffmpeg program encoding cgem's own Y4M of the same frames with the
#                 same x264 settings (preset medium, profile high, crf 18, 4 threads,
#                 keyframe every 2 s): what encoding alone costs
#     cgem/floor  wall (and CPU) of cgem over those of the floor run right after it:
#                 the median over the interleaved pairs, and the pairs' range
#     playback    wall over the video's duration
#   start-up      `cgem --version`, `cgem check SCENE` (wall, peak RSS), and
#                 `cgem render` of a 1-frame 64x48 scene (process start to exit)
#   memory        peak RSS of a 5 s and a 30 s scene at 1920x1080@60
#
# Usage: scripts/bench.sh [SCENE] [--runs N] [--sizes "WxH@FPS ..."]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${CGEM_BUILD_DIR:-$root/build}"
cgem="$build/cgem"
[ -x "$cgem" ] || "$root/scripts/build.sh"
scene="$root/scenes/cone-sweep.yaml"
runs=3
sizes="1280x720@30 1920x1080@60"
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    *) scene="$1"; shift ;;
  esac
done
command -v ffmpeg >/dev/null || { echo "bench: needs the ffmpeg program for the encode floor (apt-get install ffmpeg)" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# "WALL CPU RSS_MB" of a command (CPU and RSS from GNU time, wall from the
# nanosecond clock: GNU time's wall has 10 ms steps; output discarded).
measure() {
  local t0 t1
  t0=$(date +%s%N)
  /usr/bin/time -f "%U %S %M" -o "$tmp/time" "$@" >/dev/null 2>"$tmp/stderr" || { cat "$tmp/stderr" >&2; exit 1; }
  t1=$(date +%s%N)
  awk -v ns=$((t1 - t0)) '{printf "%.4f %.2f %.0f\n", ns / 1e9, $1 + $2, $3 / 1024}' "$tmp/time"
}
median() { sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
field() { awk -v f="$1" '{print $f}'; }

echo "cgem bench: $(basename "$scene"), $(nproc) cores, $runs interleaved runs per figure (medians)"
echo "  $("$cgem" --version), $(ffmpeg -hide_banner -version | head -1 | cut -d' ' -f1-3)"
echo

for spec in $sizes; do
  size="${spec%@*}"; fps="${spec#*@}"
  frames=$("$cgem" check "$scene" --size "$size" --fps "$fps" | sed -n 's/.* \([0-9]*\) frames.*/\1/p')
  seconds=$(awk -v n="$frames" -v f="$fps" 'BEGIN {print n / f}')
  # The frames cgem renders, as Y4M, for the floor to encode.
  "$cgem" render "$scene" --size "$size" --fps "$fps" -o "$tmp/frames.y4m" 2>/dev/null
  gop=$((2 * fps))
  : >"$tmp/cgem.txt"; : >"$tmp/floor.txt"
  for _ in $(seq "$runs"); do
    measure "$cgem" render "$scene" --size "$size" --fps "$fps" -o "$tmp/cgem.mp4" >>"$tmp/cgem.txt"
    measure ffmpeg -v error -y -i "$tmp/frames.y4m" -c:v libx264 -preset medium -profile:v high -crf 18 \
      -threads 4 -g "$gop" -pix_fmt yuv420p "$tmp/floor.mp4" >>"$tmp/floor.txt"
  done
  # (A build from before --timings existed prints no stages.)
  "$cgem" render "$scene" --size "$size" --fps "$fps" --timings -o "$tmp/timed.mp4" 2>"$tmp/timings" >/dev/null || true
  rm -f "$tmp/frames.y4m"
  cw=$(field 1 <"$tmp/cgem.txt" | median); cc=$(field 2 <"$tmp/cgem.txt" | median); cm=$(field 3 <"$tmp/cgem.txt" | median)
  fw=$(field 1 <"$tmp/floor.txt" | median); fc=$(field 2 <"$tmp/floor.txt" | median); fm=$(field 3 <"$tmp/floor.txt" | median)
  # The ratio of each pair run back to back, whose two halves saw the same
  # phase of a noisy machine: their median, and their spread.
  paste -d' ' "$tmp/cgem.txt" "$tmp/floor.txt" | awk '{printf "%.4f %.4f\n", $1 / $4, $2 / $5}' >"$tmp/pairs.txt"
  rw=$(field 1 <"$tmp/pairs.txt" | median); rc=$(field 2 <"$tmp/pairs.txt" | median)
  rlo=$(field 1 <"$tmp/pairs.txt" | sort -n | head -1); rhi=$(field 1 <"$tmp/pairs.txt" | sort -n | tail -1)
  echo "== ${size}@${fps}: $frames frames ($seconds s of video), H.264 crf 18 medium"
  sed -n 's/^  anti-aliasing:/  anti-aliasing:/p' "$tmp/timings"
  echo "  stages, ms per frame (one --timings run; GL finished after each stage):"
  awk '/^  (evaluate|tessellate|draw|antialias|readback|overlay|convert|encode) / {printf "    %-10s %7s\n", $1, $2}' "$tmp/timings"
  awk -v n="$frames" -v s="$seconds" -v cw="$cw" -v cc="$cc" -v cm="$cm" -v fw="$fw" -v fc="$fc" -v fm="$fm" \
      -v rw="$rw" -v rc="$rc" -v rlo="$rlo" -v rhi="$rhi" -v runs="$runs" 'BEGIN {
    printf "  cgem   %6.2f s wall  %6.2f s CPU  %5d MB peak RSS  %6.1f frames/s  %5.2fx playback\n", cw, cc, cm, n / cw, cw / s
    printf "  floor  %6.2f s wall  %6.2f s CPU  %5d MB peak RSS  %6.1f frames/s\n", fw, fc, fm, n / fw
    printf "  cgem / floor = %.2f (wall), %.2f (CPU): medians over the %d pairs (wall %.2f-%.2f)\n", rw, rc, runs, rlo, rhi
  }'
  echo
done

echo "== start-up"
printf 'settings: {size: [64, 48], fps: 1, duration: 1}\nobjects:\n  - arrow: {to: [1, 0, 0]}\n' >"$tmp/one.yaml"
: >"$tmp/v.txt"; : >"$tmp/c.txt"; : >"$tmp/r.txt"
for _ in $(seq "$runs"); do
  measure "$cgem" --version >>"$tmp/v.txt"
  measure "$cgem" check "$scene" >>"$tmp/c.txt"
  measure "$cgem" render "$tmp/one.yaml" -o "$tmp/one.mp4" >>"$tmp/r.txt"
done
for what in "v:cgem --version" "c:cgem check $(basename "$scene")" "r:cgem render (2 frames, 64x48, mp4)"; do
  f="${what%%:*}"; label="${what#*:}"
  w=$(field 1 <"$tmp/$f.txt" | median); m=$(field 3 <"$tmp/$f.txt" | median)
  awk -v l="$label" -v w="$w" -v m="$m" 'BEGIN {printf "  %-40s %6.0f ms  %5d MB peak RSS\n", l, w * 1000, m}'
done
echo

echo "== memory: peak RSS against duration, 1920x1080@60"
for d in 5 30; do
  printf 'settings: {size: [1920, 1080], fps: 60, duration: %s}\nvalues:\n  theta: {track: [[0, 0], [%s, 2pi]]}\n  Rv: {rotate: [1, 0, 0], axis: z, angle: theta}\nobjects:\n  - arrow: {to: Rv, color: blue}\n  - label: {at: Rv, text: "R(v)"}\n' "$d" "$d" >"$tmp/d$d.yaml"
  read -r w c m <<<"$(measure "$cgem" render "$tmp/d$d.yaml" -o "$tmp/d.mp4")"
  echo "  ${d} s scene: $m MB peak RSS ($w s wall)"
  echo "$m" >"$tmp/m$d"
done
awk -v a="$(cat "$tmp/m5")" -v b="$(cat "$tmp/m30")" 'BEGIN {printf "  30 s / 5 s = %.3f\n", b / a}'
