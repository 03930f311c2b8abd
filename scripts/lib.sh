# Sourced by the scripts (scripts/*.sh, scripts/studies/*.sh): strict mode,
# where the project is ($root) and its build ($build_dir), running as root
# through sudo when not root, and installing packages.
#   . "$(dirname "${BASH_SOURCE[0]}")/lib.sh"            (from scripts/)
#   . "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"         (from scripts/studies/)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${CGEM_BUILD_DIR:-$root/build}"

# Runs a command as root: itself when root, else through sudo.
as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

# The Debian packages cgem needs (scripts/install-deps.sh; --system adds
# the system tests' daemons). Once per run: a script it calls that asks
# again finds them installed in this environment and skips the check.
install_deps() {
  local want="${1:-base}"
  want="${want#--}"
  case " ${CGEM_DEPS_INSTALLED:-} " in *" $want "*) return 0 ;; esac
  "$root/scripts/install-deps.sh" "$@"
  export CGEM_DEPS_INSTALLED="${CGEM_DEPS_INSTALLED:-} $want"
  [ "$want" = system ] && export CGEM_DEPS_INSTALLED="$CGEM_DEPS_INSTALLED base"
  return 0
}

# Installs Debian packages when a command is missing: need COMMAND PACKAGE...
need() {
  local command="$1"; shift
  command -v "$command" >/dev/null && return 0
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -q --no-install-recommends "$@"
}
