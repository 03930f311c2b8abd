#!/usr/bin/env bash
# The Slurm job array of docs/distributed-rendering.md, for real: a one-node
# cluster (munged, slurmctld, slurmd) started here on localhost with its own
# key, ports and spool, runs the page's job script (read from the page, with
# the scene, part count and array swapped for this test's). One task's
# render is killed (SIGKILL) mid-way: its retry makes the part, and the
# join is byte for byte the single render. Then a part that cannot be made
# (a folder where its file goes): its task says so and ends FAILED, the
# join on afterok never starts, and concat --whole names the missing frames.
# Needs root and Debian's slurm-wlm and munge (scripts/test-system.sh
# installs them). Usage: slurm_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)" root="$(cd "$2" && pwd)"
started=$(date +%s)
fail() { echo "slurm_test: FAIL: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root (slurmd runs the tasks as root here)"
for c in munged munge slurmctld slurmd sbatch squeue scontrol scancel; do
  command -v "$c" >/dev/null || fail "$c not found: run scripts/test-system.sh, which installs slurm-wlm and munge"
done

T="$(mktemp -d /tmp/cgem-slurm.XXXXXX)"
cleanup() {
  scancel --quiet --full -u root 2>/dev/null || true
  for pid in slurmd slurmctld; do [ -f "$T/$pid.pid" ] && kill "$(cat "$T/$pid.pid")" 2>/dev/null || true; done
  munged --socket="$T/munge/munge.sock" --stop 2>/dev/null || true
  sleep 1
  rm -rf "$T"
}
trap cleanup EXIT
mkdir -p "$T"/{state,spool,munge,log,work/parts}
chmod 711 "$T" "$T/munge"

# munge: a throwaway key, a socket of its own.
head -c 1024 /dev/urandom > "$T/munge/munge.key"
chmod 600 "$T/munge/munge.key"
munged --force --socket="$T/munge/munge.sock" --key-file="$T/munge/munge.key" --pid-file="$T/munge/munged.pid" \
  --log-file="$T/munge/munged.log" --seed-file="$T/munge/seed"

# Ports of its own, so a cluster on this machine (or a second run) is not disturbed.
port=$(( 47000 + RANDOM % 2000 ))
host="$(hostname -s)"
cat > "$T/slurm.conf" <<CONF
ClusterName=cgemtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$T/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MinJobAge=3600
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$T/slurm.conf"
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF"
for i in $(seq 60); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 0.5; done
sinfo -h -o %T | grep -q idle || { tail "$T"/log/*.log >&2; fail "the node did not come up"; }

# The scene: long enough that a part's render can be caught running.
cd "$T/work"
cp "$root/tests/system/lesson.yaml" lesson.yaml   # long enough to catch a part mid-render
export PATH="$build:$PATH"   # cgem on the PATH, as the page asks
cgem render lesson.yaml -o whole.mp4 2>/dev/null

# The page's job script, with this test's scene, part count and array.
awk '/^## A Slurm job array/ {s = 1} s && /^```sh/ {getline; f = 1} f && /^```/ {exit} f {print}' \
  "$root/docs/distributed-rendering.md" > parts.sbatch
grep -q 'cgem render "$SCENE" --frames "$RANGE"' parts.sbatch || fail "could not read the job script from the page"
sed -i -e 's|^SCENE=.*|SCENE=lesson.yaml|' -e 's|--chunks 8|--chunks 4|' -e 's|--array=0-7|--array=0-3|' \
  -e 's|--cpus-per-task=2|--cpus-per-task=1|' parts.sbatch
mapfile -t ranges < <(cgem plan lesson.yaml --chunks 4)
[ "${#ranges[@]}" -eq 4 ] || fail "expected 4 parts, plan gave ${ranges[*]}"

# Run 1: kill task 1's first render mid-way; its retry makes the part.
array=$(sbatch --parsable parts.sbatch)
# Mid-way: its process runs and its temporary exists (it has opened its output).
victim=""
for i in $(seq 1200); do
  victim=$(pgrep -f -- "--frames ${ranges[1]} -o parts/part_001.mp4" | head -1 || true)
  [ -n "$victim" ] && compgen -G 'parts/.part_001.tmp-*' >/dev/null && break
  victim=""
  sleep 0.02
done
[ -n "$victim" ] || fail "task 1's render was never seen running"
kill -9 "$victim" || fail "task 1's render ended before it could be killed"
join=$(sbatch --parsable --dependency="afterok:$array" --wrap 'cgem concat --whole parts/part_*.mp4 -o joined.mp4')
for i in $(seq 600); do [ -z "$(squeue -h)" ] && break; sleep 0.5; done
[ -z "$(squeue -h)" ] || fail "jobs still queued: $(squeue -h)"
grep -q "part 1 (frames ${ranges[1]}): attempt 1 failed" "slurm-${array}_1.out" ||
  fail "task 1 did not report its killed attempt: $(cat "slurm-${array}_1.out")"
scontrol show job "$join" | grep -q "JobState=COMPLETED" || fail "the join did not complete: $(cat "slurm-$join.out")"
cmp whole.mp4 joined.mp4 || fail "the join differs from the single render"
cmp whole.vtt joined.vtt || fail "the join's captions differ from the single render's"
ls -A parts | grep -q '^\.part_001\.tmp-' || fail "expected the killed render's temporary in parts/ (never joined)"
echo "slurm_test: killed task 1's render (pid $victim); its retry made the part; join == single render"

# Run 2: part 2 cannot be made (a folder where its file goes).
rm -rf parts joined.mp4 joined.vtt slurm-*.out && mkdir -p parts/part_002.mp4
array=$(sbatch --parsable parts.sbatch)
join=$(sbatch --parsable --dependency="afterok:$array" --wrap 'cgem concat --whole parts/part_*.mp4 -o joined.mp4')
for i in $(seq 600); do [ -z "$(squeue -h -t RUNNING,CONFIGURING -a)" ] && [ "$(squeue -h -j "$array" | wc -l)" -eq 0 ] && break; sleep 0.5; done
grep -q "part 2 (frames ${ranges[2]}) failed: parts/part_002.mp4 not made" "slurm-${array}_2.out" ||
  fail "task 2 did not name its part: $(cat "slurm-${array}_2.out")"
scontrol show job "${array}_2" | grep -q "JobState=FAILED" || fail "task 2 is not FAILED"
for i in $(seq 20); do squeue -h -j "$join" -o %r | grep -q DependencyNeverSatisfied && break; sleep 0.5; done
squeue -h -j "$join" -o %r | grep -q DependencyNeverSatisfied || fail "the join is not held: $(squeue -h -j "$join" -o '%T %r')"
scancel "$join"
[ ! -e joined.mp4 ] || fail "a join was made without part 2"
rmdir parts/part_002.mp4
if out=$(cgem concat --whole parts/part_*.mp4 -o joined.mp4 2>&1); then fail "concat --whole joined without part 2"; fi
echo "$out" | grep -q "starts at frame $(( ${ranges[3]%-*} )) but the part before it ended at frame $(( ${ranges[1]#*-} )): a part is missing" ||
  fail "concat did not name the gap: $out"
echo "slurm_test: a part that cannot be made is named, FAILED, and the join never ran ($(( $(date +%s) - started )) s)"
