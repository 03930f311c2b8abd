#!/usr/bin/env bash
# Prints a hash of every rendered frame of every scene, one line a frame:
#   SCENE FRAME SHA256-OF-THE-PNG
# so two builds (before and after a restructuring) can be compared with diff.
# Frames are rendered small (default 320x180 at 6 fps) to keep it quick; the
# figures' single stills are included. The complete scenes of
# scenes/README.md and of README.md (yaml blocks starting with "cgem: 1") are rendered too.
# Usage: scripts/frame-hashes.sh [--size WxH] [--fps N] [SCENE ...]   (default: scenes/*.yaml)
#        scripts/frame-hashes.sh --update       rewrite tests/golden/frame-hashes.txt (what CI compares)
#        scripts/frame-hashes.sh --environment  what the hashes depend on: Mesa, LLVM, FFmpeg, the CPU's vector units
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cgem="$build_dir/cgem"
size=320x180 fps=6
environment() {
  echo "$(dpkg-query -W -f='${Package}=${Version} ' libosmesa6 libllvm15 libavcodec59 2>/dev/null)cpu: $(
    grep -o -w -E 'avx512f|avx2|fma' /proc/cpuinfo | sort -u | tr '\n' ' ')"
}
while [ $# -gt 0 ]; do
  case "$1" in
    --environment) environment; exit 0 ;;
    --update)
      golden="$root/tests/golden/frame-hashes.txt"
      { echo "# Every frame's hash, as tests/golden/golden_frames_test.sh compares (scripts/frame-hashes.sh --update)."
        echo "# environment: $(environment)"
        "$0"; } > "$golden.new"
      mv "$golden.new" "$golden"
      echo "wrote $golden ($(grep -vc '^#' "$golden") frames)"
      exit 0 ;;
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
  # The complete example scenes of scenes/README.md and of the README's front page.
  for page in scenes/README.md:readme-example README.md:front-example; do
    awk -v dir="$tmp" -v prefix="${page#*:}" '
      /^```yaml/ { inblock = 1; body = ""; next }
      /^```/ && inblock { inblock = 0; if (body ~ /^cgem: 1/) { n++; f = sprintf("%s/%s-%02d.yaml", dir, prefix, n); printf "%s", body > f; close(f) } next }
      inblock { body = body $0 "\n" }
    ' "$root/${page%%:*}"
  done
  scenes+=("$tmp"/readme-example-*.yaml "$tmp"/front-example-*.yaml)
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
