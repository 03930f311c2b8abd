#!/usr/bin/env bash
# Builds the Debian package and installs it the way a user would, with apt
# resolving its dependencies, then renders a lesson scene and a figure with
# the installed /usr/bin/cgem from an empty directory, and removes the
# package again. Changes the system (run it on a CI machine or a container).
# Usage: scripts/test-package.sh
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
build="$build_dir"
install_deps
"$root/scripts/build.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
(cd "$build" && cpack -G DEB -B "$tmp/pkg" > "$tmp/cpack.log") || { cat "$tmp/cpack.log"; exit 1; }
deb="$(ls "$tmp"/pkg/cgem_*.deb)"
cp "$deb" "$tmp/cgem.deb"
chmod 644 "$tmp/cgem.deb"; chmod 755 "$tmp"  # apt's sandbox user reads it
DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -q "$tmp/cgem.deb"
cd "$tmp"
/usr/bin/cgem --version
/usr/bin/cgem render /usr/share/cgem/scenes/cone-sweep.yaml --size 320x240 -o cone.mp4
/usr/bin/cgem still /usr/share/cgem/scenes/figure-4-decomposing-v.yaml --size 320x240 -o fig.png
ffprobe -v error -show_entries stream=codec_name,width,height -of csv=p=0 cone.mp4
[ -s fig.png ] && [ -s cone.vtt ]
DEBIAN_FRONTEND=noninteractive as_root apt-get remove -y -q cgem
echo "test-package: $(basename "$deb") installed with apt, rendered from /usr/bin/cgem, removed"
