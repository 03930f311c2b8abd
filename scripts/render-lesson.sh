#!/usr/bin/env bash
# Sets up a fresh machine, builds, and renders the lesson into out/:
#   every animation scene  scenes/NAME.yaml        -> out/NAME.mp4
#   every figure scene     scenes/figure-NAME.yaml -> out/figures/figure-NAME.png (2400 px wide, for print, MSAA)
#   out/contact-sheet.png  every animation's middle frame and every figure, captioned
# at each scene's own size and frame rate, after `cgem lint` finds every scene
# clean at 1280x720 and 640x480. Extra arguments go to every `cgem render`
# (e.g. -q l for a quick pass).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
cgem="${CGEM_BUILD_DIR:-$root/build}/cgem"
. "$root/scripts/job-pool.sh"
shopt -s nullglob
# Lint first, at 16:9 and 4:3: a frame a lecturer pauses on must not mislead.
# CGEM_LINT=warn reports the problems and renders anyway (for drafts).
lint_failed=0
for scene in "$root"/scenes/*.yaml; do
  "$cgem" lint "$scene" --size 1280x720 --size 640x480 || lint_failed=1
done
if [ "$lint_failed" = 1 ] && [ "${CGEM_LINT:-strict}" != warn ]; then
  echo "render-lesson: layout problems above; fix them (or CGEM_LINT=warn to render anyway)" >&2
  exit 1
fi
mkdir -p "$root/out/figures"
animations=0 figures=0
sheet=() figure_pngs=()
jobs=()  # "FRAMES KIND SCENE", rendered below longest first
for scene in "$root"/scenes/*.yaml; do
  name="$(basename "$scene" .yaml)"
  case "$name" in
    figure-*)
      figure_pngs+=("$root/out/figures/$name.png")
      jobs+=("1 figure $scene")
      figures=$((figures + 1)) ;;
    *)
      sheet+=("$scene")
      jobs+=("$(frames_of "$scene") video $scene")
      animations=$((animations + 1)) ;;
  esac
done
render_one() {  # KIND SCENE
  local name
  name="$(basename "$2" .yaml)"
  if [ "$1" = figure ]; then
    # Print figures are single frames: MSAA's finer edges cost nothing that matters here.
    "$cgem" still "$2" --aa msaa -o "$root/out/figures/$name.png"
  else
    "$cgem" render "$2" -o "$root/out/$name.mp4" "${render_args[@]}"
  fi
}
render_args=("$@")
# One render uses most of a core and llvmpipe and x264 the rest of the time,
# so scenes render side by side, one per core (CGEM_JOBS to choose), the
# longest first; each writes its own file.
while read -r _ kind scene; do pool_run render_one "$kind" "$scene"; done < <(printf '%s\n' "${jobs[@]}" | sort -k1,1nr -k3)
pool_wait || { echo "render-lesson: a render failed (see above)" >&2; exit 1; }
[ $((animations + figures)) -gt 0 ] || { echo "render-lesson: no scenes in $root/scenes" >&2; exit 1; }
# Animations first (their middle frames), then the figures as rendered.
"$cgem" sheet "${sheet[@]}" "${figure_pngs[@]}" -o "$root/out/contact-sheet.png" --columns 4
echo "render-lesson: $animations animation(s) in $root/out/, $figures figure(s) in $root/out/figures/, out/contact-sheet.png"
