# Sourced by the render scripts: run commands side by side, at most
# CGEM_JOBS at once (default: one per core), and learn whether any failed.
#   pool_run CMD ARGS...   starts CMD in the background once a slot is free
#   pool_wait              waits for all; fails if any of them failed
#   frames_of SCENE        the scene's frame count at its own settings (for
#                          ordering longest first; empty if check refuses it)
pool_max="${CGEM_JOBS:-$(nproc)}"
pool_failed=0
pool_run() {
  while [ "$(jobs -rp | wc -l)" -ge "$pool_max" ]; do wait -n || pool_failed=1; done
  "$@" &
}
pool_wait() {
  while [ "$(jobs -rp | wc -l)" -gt 0 ]; do wait -n || pool_failed=1; done
  [ "$pool_failed" = 0 ]
}
frames_of() { "$cgem" check "$1" 2>/dev/null | sed -n 's/.* \([0-9]*\) frames.*/\1/p'; }
