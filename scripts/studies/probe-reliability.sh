#!/usr/bin/env bash
# The probes of issue #21 (reliability, third pass), one row each: what an
# attacker or a careless user tried, as a Markdown table of exit code,
# seconds, peak RSS, cgem's first line and whether everything outside the
# output was left alone ("kept"). scripts/studies/probe-faults.sh has the older
# probes (hostile scenes, full disks, signals).
# Usage: scripts/studies/probe-reliability.sh [path/to/cgem]   (default build/cgem;
# root for the full-disk probe, skipped otherwise).
. "$(dirname "${BASH_SOURCE[0]}")/probe_lib.sh"
trap 'umount "$work"/t 2>/dev/null; rm -rf "$work"' EXIT

scene() {  # scene NAME COLOUR [SETTINGS]: a small animation with a caption
  cat > "$1" <<YAML
cgem: 1
settings: {${3:-size: [160, 120], fps: 10, duration: 2}}
values:
  theta: {track: [[0, 0], [2, 180deg]]}
captions:
  - {at: [0, 2], text: "v turns"}
objects:
  - arrow: {to: {rotate: [1, 0, 0], axis: z, angle: theta}, color: $2}
YAML
}
scene s.yaml red
printf 'the user'"'"'s file\n' > victim.txt
cp victim.txt victim.orig

echo "| # | probe | exit | s | peak MB | message | kept |"
echo "|---|---|---|---|---|---|---|"
row() {  # row N NAME CHECK -- COMMAND...
  local n="$1" name="$2" check="$3"; shift 4
  measure "$@"
  local msg
  msg="$(grep -a -v '^Command exited' err.txt out.txt | sed 's/^[^:]*txt://' | grep -a -m1 -E 'error|stale|removed|not made|refus|missing|waiting')"
  [ -z "$msg" ] && msg="$(grep -a -v '^Command exited' err.txt out.txt | sed 's/^[^:]*txt://' | grep -a -m1 -E 'wrote|build:|match|ok|cgem:')"
  local kept="yes"
  eval "$check" || kept="**NO**"
  printf '| %s | %s | %s | %s | %s | %s | %s |\n' "$n" "$name" "$code" "$secs" "$mb" "$(cell "$msg" 140)" "$kept"
}
intact() { cmp -s victim.txt victim.orig; }

# 1. A planted link under the old predictable temporary name.
row 1 "ln -s victim .out.tmp-\$\$-0.mp4; exec render -o out.mp4" "intact && [ -f out.mp4 ] && [ ! -L out.mp4 ]" -- \
  bash -c 'ln -s victim.txt .out.tmp-$$-0.mp4; exec "$0" render s.yaml -o out.mp4' "$cgem"
rm -f .out.tmp-*

# 2. Two builds of one scene into one folder at 160x120 and 320x240 at once.
mkdir -p two/scenes && cp s.yaml two/scenes/
row 2 "two builds into one --out at once, then --check" \
  "w=\$(ffprobe -v error -select_streams v -show_entries stream=width -of csv=p=0 two/out/s.mp4); grep -q \"\\\"width\\\": \$w\" two/out/manifest.json" -- \
  bash -c 'cd two && { "$0" build scenes --size 160x120 & "$0" build scenes --size 320x240; wait; } && "$0" build --check' "$cgem"

# 3. One output's disk full: the other output's old file stays.
if [ "$(id -u)" -eq 0 ]; then
  mkdir -p t && mount -t tmpfs -o size=16k tmpfs t
  cp victim.txt a.mp4
  scene long.yaml red "size: [640, 480], fps: 30, duration: 5"
  row 3 "-o a.mp4 -o t/b.webm, t/ full" "cmp -s a.mp4 victim.orig && [ -z \"\$(ls -A t)\" ]" -- \
    "$cgem" render long.yaml -o a.mp4 -o t/b.webm
  umount t
else
  echo "| 3 | (full-disk probe needs root: skipped) | | | | | |"
fi

# 4. Days of work and gigabytes of encoder, asked in a line.
scene huge.yaml blue "size: [9440, 9440], fps: 240, duration: 3600"
row 4a "check: 9440x9440, 240 fps, 3600 s" "true" -- "$cgem" check huge.yaml
row 4b "render --frames 0-1 of it to .webm" "[ ! -e h.webm ]" -- "$cgem" render huge.yaml --frames 0-1 -o h.webm

# 5. A manifest naming files outside the folder, and a FIFO.
mkdir -p m/scenes && cp s.yaml m/scenes/ && (cd m && "$cgem" build scenes >/dev/null 2>&1)
sed 's|"path": "s.mp4"|"path": "../../../etc/shadow"|' m/out/manifest.json > m/shadow.json
cp m/out/manifest.json m/good.json && cp m/shadow.json m/out/manifest.json
row 5a "build --check, manifest lists ../../../etc/shadow" "! grep -q root: out.txt err.txt" -- bash -c 'cd m && "$0" build --check' "$cgem"
cp m/good.json m/out/manifest.json && rm m/out/s.mp4 && mkfifo m/out/s.mp4
row 5b "build --check, a FIFO where s.mp4 was" "true" -- bash -c 'cd m && timeout 20 "$0" build --check' "$cgem"

# 6. An output a scene no longer makes.
mkdir -p p/scenes && scene p/scenes/s.yaml red && (cd p && "$cgem" build scenes >/dev/null 2>&1)
scene p/scenes/s.yaml red 'size: [160, 120], fps: 10, duration: 2, output: [out/moved.mp4]'
row 6 "settings.output moved, build again" "! grep -q '\"s.webm\"' p/out/manifest.json" -- bash -c 'cd p && "$0" build scenes' "$cgem"

# 7. concat's inputs.
for r in 0-9 10-19; do "$cgem" render s.yaml --frames "$r" -o "c$r.mp4" 2>/dev/null; "$cgem" render s.yaml --frames "$r" -o "c$r.avi" 2>/dev/null; done
"$cgem" render s.yaml --frames 0-9 -o c-late.avi 2>/dev/null
scene other.yaml green && "$cgem" render other.yaml --frames 10-19 -o other.mp4 2>/dev/null
printf '#EXTM3U\n#EXT-X-TARGETDURATION:2\n#EXTINF:2,\nfile:%s\n#EXT-X-ENDLIST\n' "$work/victim.txt" > hls.mp4
row 7a "concat: an HLS playlist named .mp4" "[ ! -e j.mp4 ]" -- "$cgem" concat c0-9.mp4 hls.mp4 -o j.mp4
rm -f c0-9.vtt && ln -s /dev/zero c0-9.vtt
row 7b "concat: the first part's .vtt -> /dev/zero" "[ ! -e j.mp4 ]" -- "$cgem" concat c0-9.mp4 c10-19.mp4 -o j.mp4
rm -f c0-9.vtt
cp c10-19.mp4 keep.mp4
row 7c "concat: -o is one of the parts" "cmp -s keep.mp4 c10-19.mp4" -- "$cgem" concat c0-9.mp4 c10-19.mp4 -o c10-19.mp4
row 7d "concat: AVI parts out of order" "[ ! -e j.avi ]" -- "$cgem" concat c10-19.avi c0-9.avi -o j.avi
row 7e "concat: AVI part duplicated" "[ ! -e j.avi ]" -- "$cgem" concat c0-9.avi c-late.avi -o j.avi
row 7f "concat: MP4 parts of two scenes" "[ ! -e j.mp4 ]" -- "$cgem" concat c0-9.mp4 other.mp4 -o j.mp4
row 7g "concat --whole: the last part missing" "[ ! -e j.mp4 ]" -- "$cgem" concat --whole c0-9.mp4 -o j.mp4

# 8. A caption render cannot write.
python3 -c "print('cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 1}\ncaptions:\n  - {at: [0, 1], text: \"' + 'x' * 70000 + '\"}\nobjects:\n  - arrow: {to: [1, 0, 0]}')" > longcap.yaml
row 8 "check: a 70,000-character caption" "true" -- "$cgem" check longcap.yaml

# 9. lint of 8,000 labels (was 24 s; 43,000 did not end in 600 s).
python3 -c "
print('cgem: 1\nsettings: {size: [1280, 720], fps: 10, duration: 0.1}\nobjects:')
for i in range(8000): print('  - arrow: {to: [%g, %g, 0], label: \"p%d\"}' % ((i % 100) * 0.03 - 1.5, (i // 100) * 0.03 - 1.2, i))" > labels.yaml
row 9 "lint: 8,000 labels" "true" -- timeout 300 "$cgem" lint labels.yaml

# 10. A sibling file named like a poster's SCENE@T.
mkdir -p q/scenes && scene q/scenes/alpha.yaml red && scene "q/scenes/alpha.yaml@1" blue && cp "q/scenes/alpha.yaml@1" q/blue.yaml
row 10 "alpha.yaml@1 beside alpha.yaml: alpha's poster" "cmp -s q/out/posters/alpha.png q/red.png && ! cmp -s q/red.png q/blue.png" -- \
  bash -c 'cd q && "$0" build scenes/alpha.yaml && "$0" still scenes/alpha.yaml --time 1 -o red.png && "$0" still blue.yaml --time 1 -o blue.png' "$cgem"

# 11. A sheet of three 16384x16384 PNGs.
python3 - <<'PY'
import zlib, struct
def png(path, w, h):
    raw = zlib.compress(b''.join(b'\0' + b'\x80' * (w * 3) for _ in range(h)), 9)
    chunk = lambda t, d: struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d))
    open(path, 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) + chunk(b'IDAT', raw) + chunk(b'IEND', b''))
for k in range(3): png('big%d.png' % k, 16384, 16384)
PY
row 11 "sheet of three 16384x16384 PNGs" "true" -- "$cgem" sheet big0.png big1.png big2.png -o sheet.png

# 12. build --fps.
mkdir -p f/scenes && scene f/scenes/s.yaml red
row 12 "build --fps 5" "true" -- bash -c 'cd f && "$0" build scenes --fps 5' "$cgem"

# 13. The smaller ones.
mkdir -p k/scenes && scene k/scenes/s.yaml red 'size: [160, 120], fps: 10, duration: 60' && (cd k && "$cgem" build scenes >/dev/null 2>&1)
row 13a "SIGKILLed render's temporary: --check" "true" -- bash -c '
  cd k && { "$0" render scenes/s.yaml --size 640x480 -o out/s.mp4 2>/dev/null & pid=$!; }
  for i in $(seq 200); do ls -a out | grep -q "^[.]s[.]tmp-" && break; sleep 0.05; done
  kill -9 $pid; wait $pid 2>/dev/null; touch -d "1 minute ago" out/.s.tmp-*; "$0" build --check' "$cgem"
row 13b "... then build" "[ -z \"\$(ls -A k/out | grep '^[.]s[.]tmp-')\" ]" -- bash -c 'cd k && "$0" build scenes' "$cgem"
printf 'cgem: 1\nsettings: {size: [64, 48], fps: 10, duration: 1}\ncaptions:\n  - {at: [0, 1], text: "a\\0b"}\nobjects:\n  - arrow: {to: [1, 0, 0]}\n' > nul.yaml
row 13c "a caption with NUL (\\\\0)" "true" -- "$cgem" check nul.yaml
row 13d "sheet --cell-width 2e9" "true" -- "$cgem" sheet s.yaml --cell-width 2000000000 -o x.png
mkdir -p l/scenes elsewhere && scene l/scenes/s.yaml red && mkdir -p l/out && ln -s "$work/elsewhere" l/out/posters
row 13e "a symlinked out/posters" "[ -z \"\$(ls -A elsewhere)\" ]" -- bash -c 'cd l && "$0" build scenes' "$cgem"
row 13f "build --out ''" "true" -- "$cgem" build scenes --out ''
row 13g "render --frames ''" "[ ! -e e.mp4 ]" -- "$cgem" render s.yaml --frames '' -o e.mp4
row 13h "still -o FILE/ where FILE is a file" "intact" -- "$cgem" still s.yaml -o victim.txt/
mkdir -p u/scenes && cp s.yaml "u/scenes/bad$(printf '\xff')name.yaml"
row 13i "build of a scene named with a non-UTF-8 byte" "[ ! -e u/out/manifest.json ]" -- bash -c 'cd u && "$0" build scenes' "$cgem"
mkdir -p g/scenes && scene g/scenes/ok.yaml red && scene g/scenes/bad.yaml red 'size: [66, 48], fps: 10, duration: 2, output: [out/bad.avi]'
row 13j "one scene's render fails: the other's posters" "[ -s g/out/posters/ok.png ] && [ -s g/out/ok.mp4 ]" -- bash -c 'cd g && "$0" build scenes -j 1' "$cgem"
