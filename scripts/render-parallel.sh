#!/usr/bin/env bash
# Renders one scene in parts side by side and joins them: `cgem plan` cuts
# the frames on the 2 s keyframe grid, GNU parallel runs one `cgem render
# --frames A-B` per part (here, or on other machines), `cgem concat` joins
# each output's parts by stream copy. The result decodes frame for frame as
# a single `cgem render` of the scene does.
#
#   scripts/render-parallel.sh SCENE -o OUT [-o OUT ...] [--chunks N] [-j JOBS]
#                              [-q l|m|h|k] [--size WxH] [--fps N] [other render options]
#                              [-- GNU parallel options, e.g. --sshlogin host1,host2]
#
# Outputs: .mp4, .webm or .avi (CODEC:PATH allowed). --chunks defaults to the
# core count, -j to as many jobs as parts. With --sshlogin the other machines
# need cgem on their PATH (or CGEM set to its path there) and the scene and
# the output directory at the same paths (a shared file system): the parts
# are written beside the first output.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ -n "${CGEM:-}" ]; then cgem="$CGEM"
elif [ -x "$root/build/cgem" ]; then cgem="$root/build/cgem"
else cgem=cgem; fi
command -v parallel >/dev/null || { echo "render-parallel: needs GNU parallel (apt-get install parallel)" >&2; exit 1; }

scene="" chunks="" jobs="" outputs=() frame_opts=() render_opts=() parallel_opts=()
while [ $# -gt 0 ]; do
  case "$1" in
    -o|--output) outputs+=("$2"); shift 2 ;;
    --chunks) chunks="$2"; shift 2 ;;
    -j|--jobs) jobs="$2"; shift 2 ;;
    -q|--quality|--size|--fps) frame_opts+=("$1" "$2"); shift 2 ;;
    --) shift; parallel_opts=("$@"); break ;;
    -*) render_opts+=("$1"); if [ $# -gt 1 ] && [ "${2#-}" = "$2" ] && [ -n "$scene" ]; then render_opts+=("$2"); shift; fi; shift ;;
    *) if [ -z "$scene" ]; then scene="$1"; else echo "render-parallel: unexpected argument $1" >&2; exit 2; fi; shift ;;
  esac
done
[ -n "$scene" ] && [ ${#outputs[@]} -gt 0 ] || { sed -n '8,12p' "$0" >&2; exit 2; }
chunks="${chunks:-$(nproc)}"

mapfile -t ranges < <("$cgem" plan "$scene" --chunks "$chunks" "${frame_opts[@]}")
[ ${#ranges[@]} -gt 0 ] || { echo "render-parallel: cgem plan gave no parts" >&2; exit 1; }
jobs="${jobs:-${#ranges[@]}}"

first_dir="$(dirname "${outputs[0]#*:}")"
parts="$(mktemp -d "$first_dir/.parts.XXXXXX")"
trap 'rm -rf "$parts"' EXIT
# Each output's path (after any CODEC: prefix); each part renders
# every output once: PARTS/part_K_I.EXT for output I.
paths=() part_args=()
for i in "${!outputs[@]}"; do
  out="${outputs[$i]}"
  prefix=""
  case "${out%%:*}" in "$out"|*/*|*.*) ;; *) prefix="${out%%:*}:" ;; esac
  paths+=("${out#"$prefix"}")
  part_args+=(-o "${prefix}$parts/part_{#}_$i.${paths[$i]##*.}")
done
echo "render-parallel: $(basename "$scene") in ${#ranges[@]} parts (${ranges[*]}), $jobs at a time" >&2
# A part that fails (after parallel's --retries, if given) stops the rest:
# each failed part is named from parallel's job log and nothing is joined.
if ! printf '%s\n' "${ranges[@]}" |
  parallel --will-cite --halt now,fail=1 --joblog "$parts/joblog" -j "$jobs" -q "${parallel_opts[@]}" \
    "$cgem" render "$scene" --frames {} "${frame_opts[@]}" "${render_opts[@]}" "${part_args[@]}"; then
  awk -F'\t' 'NR > 1 && ($7 != 0 || $8 != 0) {
      match($9, /--frames [0-9]+-[0-9]+/); range = substr($9, RSTART + 9, RLENGTH - 9)
      printf "render-parallel: part %s failed (exit %s, signal %s, on %s)\n", range, $7, $8, $2 }' "$parts/joblog" >&2
  echo "render-parallel: nothing joined; ${paths[*]} left as they were" >&2
  exit 1
fi

for i in "${!outputs[@]}"; do
  pieces=()
  for k in $(seq 1 ${#ranges[@]}); do pieces+=("$parts/part_${k}_$i.${paths[$i]##*.}"); done
  "$cgem" concat --whole "${pieces[@]}" -o "${paths[$i]}"
done
