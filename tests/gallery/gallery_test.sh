#!/usr/bin/env bash
# The gallery page in a real browser: cgem build renders two small captioned
# animations and a figure into a scratch directory, a local HTTP server serves
# it, and headless Chromium loads index.html?selftest. The page's self-test
# reports every video (metadata, duration), every source on its own (WebM
# and MP4), every captions track (parsed, cue count), every image (decoded);
# this script checks the report, that the page asked for nothing but its own
# directory, and that the browser's console logged no error.
# Usage: gallery_test.sh CGEM_BINARY
set -euo pipefail
cgem="$1"
command -v chromium >/dev/null || { echo "gallery_test: needs chromium (scripts/install-deps.sh installs it)" >&2; exit 1; }
tmp="$(mktemp -d)"
server=""
trap '[ -n "$server" ] && kill "$server" 2>/dev/null; rm -rf "$tmp"' EXIT
mkdir -p "$tmp/scenes"
scene() {  # NAME COLOR EXTRA
  cat > "$tmp/scenes/$1.yaml" <<YAML
cgem: 1
settings: {size: [96, 64], fps: 10, duration: 1.5}
values:
  theta: {track: [[0, 0], [1.5, 90deg]]}
  Rv: {rotate: [1, 0, 0], axis: [0, 0, 1], angle: theta}
camera: {orbit: {azimuth: 20deg, elevation: 20deg, distance: 5}}
objects:
  - arrow: {to: Rv, color: $2, radius: 0.06}
$3
YAML
}
scene spin red 'captions:
  - {at: [0, 0.7], text: "first <line> & more"}
  - {at: [0.8, 1.5], text: "θ = ${theta:deg}"}
alt: "A red arrow turns a quarter turn."'
scene turn blue 'captions:
  - {at: [0, 1.5], text: "only one"}
alt: "A blue arrow turns."'
scene figure-one green 'alt: "A green arrow, still."'
(cd "$tmp" && "$cgem" build -j 2 > build.log 2>&1) || { cat "$tmp/build.log"; exit 1; }

# A server on a free port, logging every request.
python3 -u -m http.server 0 --bind 127.0.0.1 --directory "$tmp/out" > "$tmp/server.log" 2>&1 &
server=$!
for _ in $(seq 50); do grep -q "port" "$tmp/server.log" && break; sleep 0.1; done
port="$(sed -n 's/.* port \([0-9]*\).*/\1/p' "$tmp/server.log" | head -1)"
[ -n "$port" ] || { cat "$tmp/server.log"; exit 1; }

timeout 120 chromium --headless=new --no-sandbox --disable-gpu --user-data-dir="$tmp/profile" \
  --enable-logging=stderr --v=0 --virtual-time-budget=30000 \
  --dump-dom "http://127.0.0.1:$port/index.html?selftest" > "$tmp/dom.html" 2> "$tmp/chrome.log" || {
  tail -20 "$tmp/chrome.log"; exit 1; }
timeout 60 chromium --headless=new --no-sandbox --disable-gpu --user-data-dir="$tmp/profile" --hide-scrollbars \
  --window-size=1200,1400 --virtual-time-budget=10000 --screenshot="$tmp/screenshot.png" \
  "http://127.0.0.1:$port/index.html" > /dev/null 2>&1 || true
[ -n "${CGEM_GALLERY_SCREENSHOT:-}" ] && cp "$tmp/screenshot.png" "$CGEM_GALLERY_SCREENSHOT"

python3 - "$tmp" <<'PY'
import html, json, re, sys
tmp = sys.argv[1]
dom = open(f"{tmp}/dom.html", encoding="utf-8").read()
m = re.search(r'<pre id="selftest"[^>]*data-done="1"[^>]*>(.*?)</pre>', dom, re.S)
if not m:
    sys.exit("gallery_test: the page's self-test did not finish")
r = json.loads(html.unescape(m.group(1)))
fail = []
def check(ok, what):
    if not ok: fail.append(what)
check(len(r["videos"]) == 2, f"2 videos, got {len(r['videos'])}")
for v in r["videos"]:
    check(v.get("ok") and abs(v["duration"] - v["expected"]) < 0.05, f"video {v}")
check(len(r["sources"]) == 4, f"4 sources (WebM and MP4 of each), got {len(r['sources'])}")
for s in r["sources"]:
    check(s.get("ok") and abs(s["duration"] - s["expected"]) < 0.05, f"source {s}")
check(sorted(t["cues"] for t in r["tracks"]) == [1, 2], f"tracks {r['tracks']}")
for t in r["tracks"]:
    check(t.get("ok") and t["cues"] == t["expected"], f"track {t}")
check(len(r["images"]) == 4, f"images: 1 figure, the sheet, 2 posters; got {r['images']}")
for i in r["images"]:
    check(i.get("ok") and i["width"] > 0, f"image {i}")
check(not r["errors"], f"page errors {r['errors']}")
# Nothing asked of any other host: every request the server saw, and every URL in the page.
for url in re.findall(r'(?:src|href|poster)="([^"]*)"', dom):
    check(not re.match(r"[a-z]+:", url) or url.startswith(("http://127.0.0.1", "data:")), f"external URL {url}")
log = open(f"{tmp}/chrome.log", encoding="utf-8", errors="replace").read()
console = [l for l in log.splitlines() if "CONSOLE" in l or "Failed to load resource" in l]
check(not console, f"console: {console}")
served = open(f"{tmp}/server.log").read()
check(" 404 " not in served, "a request the server could not answer:\n" + served)
if fail:
    print("gallery_test: FAILED\n  " + "\n  ".join(fail))
    sys.exit(1)
print(f"gallery_test: ok: {len(r['videos'])} videos, {len(r['sources'])} sources, {len(r['tracks'])} tracks, "
      f"{len(r['images'])} images, no errors")
PY
