# What the probe scripts share (probe-faults.sh, probe-reliability.sh): the
# cgem they try ($1, default build/cgem), a scratch folder they work in
# ($work, the current directory), and measuring one probe.
. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
set +e  # a probe's command failing is what is measured, not a reason to stop
cgem="$(realpath "${1:-$build_dir/cgem}")"
command -v /usr/bin/time >/dev/null || { echo "needs /usr/bin/time (Debian: time)" >&2; exit 2; }
work="$(mktemp -d)"
cd "$work"

# measure COMMAND...: runs it, its output in out.txt and err.txt; sets
# code (its exit status), secs (wall time) and mb (peak RSS).
measure() {
  /usr/bin/time -f "%e %M" -o t.txt "$@" >out.txt 2>err.txt
  code=$?
  local kb
  read -r secs kb < <(tail -1 t.txt)
  mb=$((kb / 1024))
}

# cell TEXT WIDTH: TEXT as a Markdown table cell: paths inside the scratch
# folder and the project shortened, unprintable bytes as ?, | escaped.
cell() {
  local text
  text="$(printf '%s' "$1" | sed "s|$work/||g; s|$root/||g" | LC_ALL=C tr -c '[:print:]' '?' | cut -c1-"$2")"
  printf '%s' "${text//|/\\|}"
}
