#!/usr/bin/env bash
# scripts/render-parallel.sh over ssh, for real: an sshd started here on
# 127.0.0.1 (its own port, host key and a throwaway client key), GNU
# parallel's --sshlogin to it, two parts at a time. One part's render is
# killed (SIGKILL) mid-way: with --retries 2 the part is made again and
# the join is byte for byte the single render; without retries the script
# fails naming nothing joined (no output, the other outputs' old files
# kept). Needs root, openssh-server and GNU parallel (scripts/test-system.sh
# installs them). Usage: ssh_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)" root="$(cd "$2" && pwd)"
started=$(date +%s)
fail() { echo "ssh_test: FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root (sshd runs as root here)"
for c in /usr/sbin/sshd ssh ssh-keygen parallel; do
  command -v "$c" >/dev/null || fail "$c not found: run scripts/test-system.sh, which installs openssh-server and parallel"
done

T="$(mktemp -d /tmp/cgem-ssh.XXXXXX)"
cleanup() {
  [ -f "$T/sshd.pid" ] && kill "$(cat "$T/sshd.pid")" 2>/dev/null || true
  rm -rf "$T"
}
trap cleanup EXIT
chmod 755 "$T"
ssh-keygen -q -t ed25519 -N '' -f "$T/host_key"
ssh-keygen -q -t ed25519 -N '' -f "$T/client_key"
cp "$T/client_key.pub" "$T/authorized_keys"
port=$(( 22000 + RANDOM % 2000 ))
cat > "$T/sshd_config" <<CONF
ListenAddress 127.0.0.1
Port $port
HostKey $T/host_key
PidFile $T/sshd.pid
AuthorizedKeysFile $T/authorized_keys
PermitRootLogin prohibit-password
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
StrictModes no
MaxStartups 20
# The remote side keeps the caller's PATH for cgem (set in the command) only.
AcceptEnv CGEM
CONF
mkdir -p /run/sshd
/usr/sbin/sshd -f "$T/sshd_config" -E "$T/sshd.log"
ssh_cmd="ssh -p $port -i $T/client_key -o BatchMode=yes -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null -o LogLevel=ERROR"
for i in $(seq 40); do $ssh_cmd 127.0.0.1 true 2>/dev/null && break; sleep 0.25; done
$ssh_cmd 127.0.0.1 true || { cat "$T/sshd.log" >&2; fail "cannot ssh to the test sshd"; }

mkdir -p "$T/work" && cd "$T/work"
cp "$root/tests/system/lesson.yaml" lesson.yaml   # long enough to catch a part mid-render
"$build/cgem" render lesson.yaml -o whole.mp4 -o whole.webm 2>/dev/null
mapfile -t ranges < <("$build/cgem" plan lesson.yaml --chunks 4)
[ "${#ranges[@]}" -eq 4 ] || fail "expected 4 parts, plan gave ${ranges[*]}"

# kill_part RANGE: SIGKILLs the first render of that part once it runs (in the background).
# Mid-way: its process runs and has opened its output (its temporary exists).
kill_part() {
  (for i in $(seq 1200); do
     pid=$(pgrep -f -- "lesson.yaml --frames $1 " | head -1 || true)
     part=$(pgrep -af -- "lesson.yaml --frames $1 " | head -1 | grep -o 'part_[0-9]*_0' || true)
     if [ -n "$pid" ] && [ -n "$part" ] && compgen -G "$T/work/.parts.*/.${part}.tmp-*" >/dev/null; then
       kill -9 "$pid" && echo "$pid" > "$T/killed"
       exit 0
     fi
     sleep 0.02
   done) &
}

# Over ssh (the same machine: the paths are shared), two parts at a time, with retries.
export CGEM="$build/cgem"
kill_part "${ranges[2]}"
killer=$!
bash "$root/scripts/render-parallel.sh" "$T/work/lesson.yaml" -o "$T/work/joined.mp4" -o "$T/work/joined.webm" \
  --chunks 4 -j 2 -- --ssh "$ssh_cmd" --sshlogin 2/127.0.0.1 --retries 2 2> run1.log ||
  { cat run1.log >&2; fail "render-parallel over ssh failed"; }
wait "$killer"
[ -s "$T/killed" ] || fail "part ${ranges[2]}'s render was never seen running"
cmp whole.mp4 joined.mp4 || fail "the MP4 join differs from the single render"
cmp whole.webm joined.webm || fail "the WebM join differs from the single render"
cmp whole.vtt joined.vtt || fail "the join's captions differ"
grep -q "in 4 parts" run1.log || fail "the script did not say it rendered 4 parts: $(cat run1.log)"
echo "ssh_test: killed part ${ranges[2]}'s render (pid $(cat "$T/killed")) over ssh; retried; joins == single render"

# Without retries: the script fails, names the part, and joins nothing.
rm -f "$T/killed"
cp joined.mp4 kept.mp4
kill_part "${ranges[1]}"
killer=$!
if bash "$root/scripts/render-parallel.sh" "$T/work/lesson.yaml" -o "$T/work/joined.mp4" --chunks 4 -j 2 \
     -- --ssh "$ssh_cmd" --sshlogin 2/127.0.0.1 2> run2.log; then
  fail "render-parallel succeeded though a part was killed"
fi
wait "$killer"
[ -s "$T/killed" ] || fail "part ${ranges[1]}'s render was never seen running"
grep -q "part ${ranges[1]} failed" run2.log || fail "the failed part was not named: $(cat run2.log)"
cmp kept.mp4 joined.mp4 || fail "a failed run replaced the old output"
ls -A | grep -q '^\.parts\.' && fail "the parts folder was left behind: $(ls -A)"
sed "s/^/ssh_test:   | /" run2.log
echo "ssh_test: without retries the failed part is named and the old output kept ($(( $(date +%s) - started )) s)"
