#!/usr/bin/env bash
# cgem's Cinepak encoder against FFmpeg's (the one the AVI sets used before):
# quality (RGB PSNR against the rendered frames), size and encoding time on
# the same frames of a lesson scene. FFmpeg's encoder takes about a second a
# 640x480 frame, so only the first N frames are compared (our encoder is
# causal: the first N frames of a full render are what an N-frame render gives).
#
#   ffmpeg   the ffmpeg program: -c:v cinepak with its defaults, on the PNGs
#   cgem     `cgem render -o cinepak:x.avi`; time is its encode stage (--timings)
#
# Usage: scripts/studies/cinepak-study.sh [SCENE] [--frames N] [--size WxH]
. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
build="$build_dir"
cgem="$build/cgem"
[ -x "$cgem" ] || "$root/scripts/build.sh"
scene="$root/scenes/cone-sweep.yaml"
frames=60
size=640x480
while [ $# -gt 0 ]; do
  case "$1" in
    --frames) frames="$2"; shift 2 ;;
    --size) size="$2"; shift 2 ;;
    *) scene="$1"; shift ;;
  esac
done
command -v ffmpeg >/dev/null || { echo "cinepak-study: needs the ffmpeg program (apt-get install ffmpeg)" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# 30 fps throughout: PNG sequences are read at 25 fps unless told, and the
# PSNR filter pairs frames by time. One render gives the reference PNGs and our AVI, so both see the same frames.
"$cgem" render "$scene" --size "$size" --fps 30 --timings -o "$tmp/png/" -o "cinepak:$tmp/cgem.avi" 2>"$tmp/timings" >/dev/null
ours_ms=$(sed -n 's/^ *encode *\([0-9.]*\) ms.*/\1/p' "$tmp/timings" | head -1)
t0=$(date +%s%N)
ffmpeg -hide_banner -loglevel error -framerate 30 -i "$tmp/png/frame_%05d.png" -frames:v "$frames" -c:v cinepak -g 60 "$tmp/ffmpeg.avi"
t1=$(date +%s%N)
theirs_ms=$(awk -v ns=$((t1 - t0)) -v n="$frames" 'BEGIN {printf "%.1f", ns / 1e6 / n}')

# RGB PSNR over the first N frames, and the bytes of their packets.
psnr() {
  ffmpeg -hide_banner -i "$1" -framerate 30 -i "$tmp/png/frame_%05d.png" -frames:v "$frames" \
    -lavfi "[0:v]format=rgb24[a];[1:v]format=rgb24[b];[a][b]psnr" -f null - 2>&1 |
    sed -n 's/.*PSNR .*average:\([0-9.inf]*\).*/\1/p'
}
bytes() {
  ffprobe -v error -select_streams v:0 -read_intervals "%+#$frames" -show_entries packet=size -of csv=p=0 "$1" |
    awk '{s += $1} END {print s}'
}
echo "Cinepak, $(basename "$scene") at $size, first $frames frames"
printf '  %-8s %9s %12s %14s\n' encoder "PSNR dB" "bytes" "ms per frame"
printf '  %-8s %9s %12s %14s\n' ffmpeg "$(psnr "$tmp/ffmpeg.avi")" "$(bytes "$tmp/ffmpeg.avi")" "$theirs_ms"
printf '  %-8s %9s %12s %14s\n' cgem "$(psnr "$tmp/cgem.avi")" "$(bytes "$tmp/cgem.avi")" "$ours_ms"
