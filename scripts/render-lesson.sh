#!/usr/bin/env bash
# Sets up a fresh machine, builds, and renders the lesson into out/:
#   every animation scene  scenes/NAME.yaml        -> out/NAME.mp4
#   every figure scene     scenes/figure-NAME.yaml -> out/figures/figure-NAME.png (2400 px wide, for print, MSAA)
#   out/contact-sheet.png  every animation's middle frame and every figure, captioned
#   out/manifest.json      every file with its SHA-256 and content key (cgem build)
# at each scene's own size and frame rate, after `cgem lint` finds every scene
# clean at 1280x720 and 640x480. Extra arguments go to `cgem build` (e.g. -q l
# for a quick pass of the animations, --force to render everything).
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
install_deps
"$root/scripts/build.sh"
cgem="$build_dir/cgem"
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
# cgem build renders what changed since the last run (content keys, recorded
# in out/manifest.json), scenes side by side, one per core (CGEM_JOBS to
# choose): animations to out/NAME.mp4, figures to out/figures/ (MSAA, for
# print), then the contact sheet. A second run with nothing changed renders
# nothing.
jobs=()
[ -n "${CGEM_JOBS:-}" ] && jobs=(-j "$CGEM_JOBS")
cd "$root"
"$cgem" build scenes --out out "${jobs[@]}" "$@"
