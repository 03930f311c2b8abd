#!/usr/bin/env bash
# Every animation of the lesson, cut by `cgem plan` into 3 parts, rendered
# through scripts/render-parallel.sh (GNU parallel) and joined by `cgem
# concat`, decodes frame for frame (FFmpeg's framemd5 of every frame) as the
# single render does, for MP4, WebM and AVI; the joined MP4 and WebM keep
# their captions track (the same cues as the single render's).
# Usage: chunks_test.sh CGEM_BINARY SOURCE_DIR
set -euo pipefail
cgem="$1"
src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
hashes() { ffmpeg -v error -i "$1" -map 0:v -f framemd5 - | grep -v '^#'; }
cues() { ffmpeg -v error -i "$1" -map 0:s -f srt - 2>/dev/null; }
failed=0 scenes=0
for scene in "$src"/scenes/*.yaml; do
  name="$(basename "$scene" .yaml)"
  case "$name" in figure-*) continue ;; esac
  scenes=$((scenes + 1))
  "$cgem" render "$scene" --size 160x120 -o "$tmp/$name.whole.mp4" -o "$tmp/$name.whole.webm" -o "$tmp/$name.whole.avi" 2> "$tmp/log"
  CGEM="$cgem" "$src/scripts/render-parallel.sh" "$scene" --size 160x120 --chunks 3 -j 2 \
    -o "$tmp/$name.joined.mp4" -o "$tmp/$name.joined.webm" -o "$tmp/$name.joined.avi" 2>> "$tmp/log" ||
    { cat "$tmp/log"; exit 1; }
  parts="$("$cgem" plan "$scene" --size 160x120 --chunks 3 | wc -l)"
  [ "$parts" = 3 ] || { echo "chunks_test: $name: plan gave $parts parts, not 3"; failed=1; }
  for ext in mp4 webm avi; do
    whole="$(hashes "$tmp/$name.whole.$ext")"
    joined="$(hashes "$tmp/$name.joined.$ext")"
    if [ -z "$whole" ] || [ "$whole" != "$joined" ]; then
      echo "chunks_test: $name.$ext: the join differs from the single render ($(wc -l <<< "$whole") vs $(wc -l <<< "$joined") frames)"
      diff <(echo "$whole") <(echo "$joined") | head -5 || true
      failed=1
    fi
  done
  for ext in mp4 webm; do
    [ "$(ffprobe -v error -select_streams s -show_entries stream=codec_type -of csv=p=0 "$tmp/$name.joined.$ext")" = subtitle ] ||
      { echo "chunks_test: $name.$ext: no captions track after the join"; failed=1; }
    [ "$(cues "$tmp/$name.whole.$ext")" = "$(cues "$tmp/$name.joined.$ext")" ] ||
      { echo "chunks_test: $name.$ext: the joined captions differ"; failed=1; }
  done
done
[ "$scenes" -gt 0 ] || { echo "chunks_test: no animation scenes in $src/scenes"; exit 1; }
[ "$failed" = 0 ] || exit 1
echo "chunks_test: ok: $scenes scenes in 3 parts each, joined = single render for MP4, WebM and AVI"
