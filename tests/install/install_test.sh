#!/usr/bin/env bash
# The installed layout and the Debian package, without touching the system:
#  1. `cmake --install` into a scratch prefix; from another directory, with
#     only PREFIX/bin on PATH for cgem, render a lesson scene (MP4 + captions),
#     a still (the image plugin from libexec/cgem/) and a small `cgem build`;
#     without PREFIX/libexec/cgem/cgem-media, render says where it looked.
#  2. `cpack -G DEB`: the package's Depends (computed by dpkg-shlibdeps)
#     names FFmpeg, Mesa, OpenImageIO and fonts-stix; its files are the
#     installed layout under /usr; extracted, it renders too.
# Usage: install_test.sh BUILD_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "install_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install failed"; }
for f in bin/cgem libexec/cgem/cgem-media libexec/cgem/cgem-imageio.so share/cgem/scenes/cone-sweep.yaml \
         share/cgem/scenes/README.md share/doc/cgem/README.md share/doc/cgem/docs/cli.md; do
  [ -e "$tmp/prefix/$f" ] || fail "not installed: $f"
done
run_from() {  # PREFIX: cgem from PREFIX/bin renders in a fresh directory
  local prefix="$1" work
  work="$(mktemp -d "$tmp/work.XXXX")"
  (cd "$work" && env PATH="$prefix/bin:/usr/bin:/bin" cgem --version > version.txt &&
    env PATH="$prefix/bin:/usr/bin:/bin" cgem render "$prefix/share/cgem/scenes/cone-sweep.yaml" --size 160x120 -o a.mp4 2> render.log &&
    env PATH="$prefix/bin:/usr/bin:/bin" cgem still "$prefix/share/cgem/scenes/figure-1-angle-and-axis.yaml" --size 160x120 -o f.png 2> still.log) ||
    { cat "$work"/*.log 2>/dev/null; fail "rendering with $prefix/bin/cgem failed"; }
  [ "$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height -of csv=p=0 "$work/a.mp4")" = "h264,160,120" ] ||
    fail "a.mp4 is not a 160x120 H.264 video"
  [ "$(ffprobe -v error -select_streams s:0 -show_entries stream=codec_name -of csv=p=0 "$work/a.mp4")" = "mov_text" ] ||
    fail "a.mp4 has no captions track"
  head -1 "$work/a.vtt" | grep -qx WEBVTT || fail "no a.vtt beside a.mp4"
  [ "$(ffprobe -v error -show_entries stream=width -of csv=p=0 "$work/f.png")" = "160" ] || fail "f.png is not 160 wide"
  echo "$work"
}
work="$(run_from "$tmp/prefix")"
grep -q "0.1" "$work/version.txt" || fail "cgem --version printed $(cat "$work/version.txt")"
# cgem build from the installed tree: the scenes it was given, into out/.
mkdir -p "$work/b/scenes"
cp "$tmp/prefix/share/cgem/scenes/figure-6-2d-rotation.yaml" "$work/b/scenes/"
(cd "$work/b" && env PATH="$tmp/prefix/bin:/usr/bin:/bin" cgem build --size 160x120 > build.log 2>&1) || { cat "$work/b/build.log"; fail "cgem build failed"; }
[ -s "$work/b/out/figures/figure-6-2d-rotation.png" ] && [ -s "$work/b/out/manifest.json" ] && [ -s "$work/b/out/index.html" ] ||
  fail "cgem build made no figure, manifest or page"
# The helper is looked for where the install put it, and missed it says so.
mv "$tmp/prefix/libexec/cgem/cgem-media" "$tmp/cgem-media.away"
if (cd "$work" && env PATH="$tmp/prefix/bin:/usr/bin:/bin" cgem render "$tmp/prefix/share/cgem/scenes/cone-sweep.yaml" -o b.mp4 2> missing.log); then
  fail "render worked without cgem-media"
fi
grep -q "libexec/cgem/cgem-media" "$work/missing.log" || { cat "$work/missing.log"; fail "the error does not say where it looked"; }
# --help still helps: the light commands (exit 0), and a note of what is missing.
env PATH="$tmp/prefix/bin:/usr/bin:/bin" cgem --help > "$work/help.out" 2> "$work/help.err" || fail "cgem --help failed without cgem-media"
grep -q "check" "$work/help.out" || { cat "$work/help.out"; fail "cgem --help without cgem-media lists no commands"; }
grep -q "note: render, still, sheet, build and concat need cgem-media" "$work/help.err" || { cat "$work/help.err"; fail "no note of the missing cgem-media"; }
mv "$tmp/cgem-media.away" "$tmp/prefix/libexec/cgem/cgem-media"

# The Debian package.
(cd "$build" && cpack -G DEB -B "$tmp/pkg" > "$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack failed"; }
deb="$(ls "$tmp"/pkg/cgem_*.deb)"
depends="$(dpkg-deb -f "$deb" Depends)"
for d in libavcodec libavformat libswscale libosmesa6 libopenimageio libyaml-cpp libfreetype6 libnettle fonts-stix; do
  case "$depends" in *"$d"*) ;; *) fail "Depends lacks $d: $depends" ;; esac
done
contents="$(dpkg-deb -c "$deb")"
for f in ./usr/bin/cgem ./usr/libexec/cgem/cgem-media ./usr/libexec/cgem/cgem-imageio.so ./usr/share/cgem/scenes/cone-sweep.yaml; do
  grep -q " $f\$" <<< "$contents" || fail "the package lacks $f"
done
dpkg-deb -x "$deb" "$tmp/extracted"
run_from "$tmp/extracted/usr" > /dev/null
echo "install_test: ok: installed tree and $(basename "$deb") render from PATH; Depends: $depends"
