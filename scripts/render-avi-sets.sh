#!/usr/bin/env bash
# The handout's original download sets: every animation scene in scenes/
# (not the figure-* stills) rendered once and encoded three ways,
#   out/cinepak/NAME.avi    Cinepak (the original)
#   out/msmpeg4/NAME.avi    Microsoft MPEG-4 v3 (FourCC MP43)
#   out/divx/NAME.avi       DivX MPEG-4 (FourCC DX50)
# at 640x480 unless told otherwise, then packs the two extra sets as
# out/MicrosoftMPEG4.zip and out/DivxMPEG4.zip. Sets up a fresh machine and
# builds first, like render-lesson.sh.
#
# Extra arguments go to every `cgem render` and must suit all three codecs,
# e.g. --size 320x240, --fps 15, -q l, --samples 8 (a -q or --size replaces
# the 640x480 default).
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
install_deps
"$root/scripts/build.sh"
cgem="$build_dir/cgem"
out="$root/out"

size=(--size 640x480)
for arg in "$@"; do
  case "$arg" in
    --size|--size=*|-q|-q?|--quality|--quality=*) size=() ;;
  esac
done

shopt -s nullglob
scenes=()
for scene in "$root"/scenes/*.yaml; do
  case "$(basename "$scene")" in figure-*) continue ;; esac
  scenes+=("$scene")
done
[ ${#scenes[@]} -gt 0 ] || { echo "render-avi-sets: no animation scenes in $root/scenes" >&2; exit 1; }

mkdir -p "$out/cinepak" "$out/msmpeg4" "$out/divx"
render_sets() {
  local scene="$1" name
  name="$(basename "$scene" .yaml)"
  # One render, three encoders: CODEC:PATH picks each output's codec.
  "$cgem" render "$scene" "${size[@]}" "${render_args[@]}" \
    -o "cinepak:$out/cinepak/$name.avi" \
    -o "msmpeg4v3:$out/msmpeg4/$name.avi" \
    -o "divx:$out/divx/$name.avi"
}
render_args=("$@")
# Each render is mostly one thread (three one-thread encoders after llvmpipe):
# scenes render side by side, one per core (CGEM_JOBS to choose), longest
# first so the last to finish is a short one. Each scene's files are its own,
# so the bytes are the same as one at a time.
. "$root/scripts/job-pool.sh"
mapfile -t by_length < <(for scene in "${scenes[@]}"; do echo "$(frames_of "$scene") $scene"; done |
  sort -k1,1nr -k2 | cut -d' ' -f2-)
for scene in "${by_length[@]}"; do pool_run render_sets "$scene"; done
pool_wait || { echo "render-avi-sets: a render failed (see above); the sets are incomplete" >&2; exit 1; }

# Deterministic archives: entries in a fixed (C locale) order, no extra file
# attributes (-X: no uid/gid or extended times), no directory entries (-D),
# and every entry's mode and time fixed, so the same videos give the same zip
# bytes. Mode and time are set on copies, not on the sets themselves.
stage="$(mktemp -d "$out/.pack.XXXXXX")"
trap 'rm -rf "$stage"' EXIT
mapfile -t names < <(for scene in "${scenes[@]}"; do echo "$(basename "$scene" .yaml).avi"; done | LC_ALL=C sort)
pack() {  # pack SET_DIR ZIP_NAME FOLDER_IN_ZIP
  local set="$1" zip="$2" folder="$3" n
  local entries=()
  mkdir "$stage/$folder"
  for n in "${names[@]}"; do
    cp "$set/$n" "$stage/$folder/$n"
    chmod 644 "$stage/$folder/$n"
    TZ=UTC touch -d '2000-01-01 00:00:00' "$stage/$folder/$n"
    entries+=("$folder/$n")
  done
  (cd "$stage" && TZ=UTC zip -q -X -D "$zip" "${entries[@]}")
  mv -f "$stage/$zip" "$out/$zip"  # whole or not at all
}
pack "$out/msmpeg4" MicrosoftMPEG4.zip MicrosoftMPEG4
pack "$out/divx" DivxMPEG4.zip DivxMPEG4

for set in cinepak msmpeg4 divx; do
  for scene in "${scenes[@]}"; do
    f="$out/$set/$(basename "$scene" .yaml).avi"
    info="$(ffprobe -v error -select_streams v:0 -count_packets \
      -show_entries stream=codec_name,codec_tag_string,width,height,nb_read_packets -of csv=p=0 "$f")"
    echo "render-avi-sets: $f: $info"
  done
done
echo "render-avi-sets: ${#scenes[@]} scene(s) in $out/{cinepak,msmpeg4,divx}/, $out/MicrosoftMPEG4.zip, $out/DivxMPEG4.zip"
