#!/usr/bin/env bash
# Tries cgem as a hostile user or a failing machine would: bad and huge
# scenes, full disks, a read-only folder, signals at each phase, lost output,
# two renders to one file. Prints a Markdown table: each probe, exit code,
# seconds, peak RSS, cgem's first line of message, and whether anything the
# user had was lost or anything half-written was left ("kept").
# Usage: scripts/studies/probe-faults.sh [path/to/cgem]   (default build/cgem; run as
# root for the tmpfs probes, which are skipped otherwise).
. "$(dirname "${BASH_SOURCE[0]}")/probe_lib.sh"
trap 'umount "$work"/full "$work"/ro 2>/dev/null; rm -rf "$work"' EXIT
corpus="$root/tests/fuzz/corpus"

cat > tiny.yaml <<'YAML'
settings: {size: [160, 120], fps: 10, duration: 2}
values:
  theta: {track: [[0, 0], [2, 180deg]]}
objects:
  - arrow: {to: {rotate: [1, 0, 0], axis: z, angle: theta}, label: "**v**"}
YAML
cat > long.yaml <<'YAML'
settings: {size: [640, 480], fps: 30, duration: 20}
values:
  theta: {track: [[0, 0], [20, 720deg]]}
objects:
  - arrow: {to: {rotate: [1, 0, 0], axis: z, angle: theta}, label: "**v**"}
YAML
printf 'the user'"'"'s old file\n' > old.txt

echo "| probe | exit | s | peak MB | message | kept |"
echo "|---|---|---|---|---|---|"

# row NAME KEPT-CHECK -- COMMAND...: runs the command, measures it, checks.
row() {
  local name="$1" check="$2"; shift 3
  measure "$@"
  local msg
  msg="$(grep -a -v '^Command exited' err.txt | grep -a -m1 -E 'error|interrupted')"
  [ -z "$msg" ] && msg="$(grep -a -v '^Command exited' err.txt | grep -a -m1 -E 'warning|cgem:|wrote|ok')"
  [ -z "$msg" ] && msg="$(head -c 150 out.txt | tr '\n' ' ')"
  local kept="yes"
  eval "$check" || kept="**NO**"
  printf '| %s | %s | %s | %s | %s | %s |\n' "$name" "$code" "$secs" "$mb" "$(cell "$msg" 150)" "$kept"
  # A temporary one probe left (a process the kernel killed cannot remove
  # it) is reported on that probe's row only, not on every row after it.
  find . -maxdepth 1 -name '.*.tmp-*' -exec rm -rf {} + 2>/dev/null || true
}
no_temps() { ! ls -A . | grep -q '^\.'; }          # no hidden temporaries left here
intact() { cmp -s "$1" old.txt; }                  # the user's file is unchanged
fresh() { cp old.txt "$1"; }

# ---- bad and hostile scenes: refused by check and by render alike -------------
for f in "$corpus"/*.yaml; do
  n="$(basename "$f" .yaml)"
  row "check $n" "true" -- "$cgem" check "$f"
  fresh out.mp4
  row "render $n" "intact out.mp4 || [ \$(stat -c%s out.mp4) -gt 1000 ]; no_temps" -- timeout 120 "$cgem" render "$f" --fps 2 -o out.mp4
done
row "check a directory" "true" -- "$cgem" check "$work"
row "check /dev/zero" "true" -- timeout 60 "$cgem" check /dev/zero
row "still --time -1" "true" -- "$cgem" still tiny.yaml --time -1 -o x.png
row "still --time nan" "true" -- "$cgem" still tiny.yaml --time nan -o x.png
row "render --size 65x48 to .mp4" "true" -- "$cgem" render tiny.yaml --size 65x48 -o odd.mp4
row "render --size 16384x16384" "true" -- "$cgem" render tiny.yaml --size 16384x16384 -o big.mp4
name="$(printf 'n%.0s' {1..251}).mp4"
row "a 255-byte file name" "[ -s $name ] && no_temps" -- "$cgem" render tiny.yaml -o "$name"
rm -f "$name"

# ---- lost output ------------------------------------------------------------------
row "matrix --json > /dev/full" "true" -- sh -c "'$cgem' matrix --axis 1,2,2 --angle 90deg --json >/dev/full"
row "check with stdout closed" "true" -- sh -c "'$cgem' check tiny.yaml >&-"
row "render -o - > /dev/full" "no_temps" -- sh -c "'$cgem' render tiny.yaml -o - >/dev/full"

# ---- full disks and a read-only folder (root: tmpfs mounts) ---------------------
if [ "$(id -u)" -eq 0 ]; then
  mkdir -p full ro
  # A disk with a few KiB left: the old file, then filler up to the brim, then 8 KiB freed.
  mount -t tmpfs -o size=1m tmpfs full
  fill() { cat /dev/zero > full/filler 2>/dev/null; truncate -s -8192 full/filler; }
  for ext in png jpg tif; do
    cp old.txt "full/keep.$ext"; fill
    row "still to a full disk (.$ext)" "intact full/keep.$ext && [ \$(ls -A full | wc -l) -eq 2 ]" -- \
      "$cgem" still tiny.yaml -o "full/keep.$ext" --size 1280x720
    rm -f "full/keep.$ext" full/filler
  done
  for ext in mp4 webm avi gif y4m; do
    cp old.txt "full/keep.$ext"; fill
    # long.yaml at 10 fps: 200 frames, far more than the 8 KiB left (tiny.yaml's 20
    # frames now fit in it as WebM).
    row "render to a full disk (.$ext)" "intact full/keep.$ext && [ \$(ls -A full | wc -l) -eq 2 ]" -- \
      "$cgem" render long.yaml -o "full/keep.$ext" --size 320x240 --fps 10
    rm -f "full/keep.$ext" full/filler
  done
  fill
  row "render a PNG sequence to a full disk" "[ \$(ls -A full | wc -l) -eq 1 ]" -- \
    "$cgem" render tiny.yaml -o full/seq/ --size 640x480
  rm -f full/filler
  umount full
  mount -t tmpfs -o size=1m tmpfs ro && cp old.txt ro/keep.mp4 && mount -o remount,ro ro
  row "render into a read-only folder" "intact ro/keep.mp4 && [ \$(ls -A ro | wc -l) -eq 1 ]" -- \
    "$cgem" render tiny.yaml -o ro/keep.mp4
  row "still into a read-only folder" "[ \$(ls -A ro | wc -l) -eq 1 ]" -- "$cgem" still tiny.yaml -o ro/x.png
  umount ro
else
  echo "| (full disk and read-only probes need root: skipped) | | | | | |"
fi

# ---- signals at each phase ----------------------------------------------------------
# signal_at DELAY SIGNAL OUTPUT: starts a render of long.yaml and signals it.
signal_run() {
  # Job control, so the background render does not start with SIGINT ignored
  # (what a script's background jobs get); a terminal's Ctrl-C is the case tried.
  set -m
  local delay="$1" sig="$2" out="$3"; shift 3
  "$cgem" render long.yaml -o "$out" "$@" 2>err.inner &
  local pid=$!
  sleep "$delay"; kill -s "$sig" "$pid"; wait "$pid"
  local code=$?
  cat err.inner >&2
  return $code
}
for phase in "0.02 before the first frame" "0.6 mid-render" ; do
  delay="${phase%% *}"; what="${phase#* }"
  for sig in INT TERM; do
    fresh keep.mp4
    row "SIG$sig $what (.mp4)" "intact keep.mp4 && no_temps" -- bash -c "$(declare -f signal_run); cgem='$cgem' signal_run $delay $sig keep.mp4"
  done
done
# A GIF keeps its frames, then builds one palette and encodes at the end:
# timed once whole, then signalled in the last tenth of that time.
# (480x360: renders are fast now, and the palette's share of the time grows
# with the frame, so the signal lands in it and not after the end.)
start=$(date +%s%N); "$cgem" render long.yaml -o whole.gif --size 480x360 2>/dev/null; rm -f whole.gif
late=$(( ($(date +%s%N) - start) * 85 / 100 / 1000000 ))
fresh keep.gif
row "SIGINT while a GIF's palette is built ($late ms in)" "intact keep.gif && no_temps" -- \
  bash -c "$(declare -f signal_run); cgem='$cgem' signal_run $(printf '%d.%03d' $((late / 1000)) $((late % 1000))) INT keep.gif --size 480x360"
fresh keep.y4m
row "SIGTERM while writing a blocked pipe" "intact keep.y4m && no_temps" -- bash -c "
  mkfifo pipe; ( exec 3<pipe; sleep 5 ) & '$cgem' render long.yaml -o - > pipe & pid=\$!
  sleep 1.5; kill -TERM \$pid; wait \$pid"
rm -f pipe
fresh keep.png
row "SIGTERM during a still" "intact keep.png && no_temps" -- bash -c "
  '$cgem' still long.yaml --size 3840x2160 --samples 8 -o keep.png & pid=\$!; sleep 0.3; kill -TERM \$pid; wait \$pid"

# ---- two renders to one output -----------------------------------------------------
row "two renders to one file at once" "[ \$(ls -A . | grep -c '^\.') -eq 0 ] && [ -s same.mp4 ]" -- bash -c "
  '$cgem' render tiny.yaml -o same.mp4 & '$cgem' render tiny.yaml -o same.mp4; wait"
