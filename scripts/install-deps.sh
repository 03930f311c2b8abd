#!/usr/bin/env bash
# Installs the Debian packages cgem needs to build, test and render. Idempotent:
# installs only what is missing, runs `apt-get update` only when something is.
#   scripts/install-deps.sh            what building, the tests and rendering need
#   scripts/install-deps.sh --system   and what the system tests start (tests/system/:
#                                      a one-node Slurm with munge, an sshd)
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libosmesa6-dev                 # offscreen OpenGL (Mesa llvmpipe)
  libglm-dev                     # vector and matrix math
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev   # in-process encoding
  libopenimageio-dev             # PNG stills
  libyaml-cpp-dev                # scene files
  libfreetype-dev fonts-stix     # label text: FreeType and the STIX math fonts
  libcli11-dev                   # command-line parsing (header-only)
  nettle-dev                     # SHA-256 for cgem build's manifest and content keys
  nlohmann-json3-dev             # cgem build's manifest (JSON; header-only)
  libgtest-dev                   # unit tests
  ffmpeg                         # ffprobe, used by tests/scripts to check what we wrote
  zip                            # render-avi-sets.sh packs the MPEG-4 sets
  python3 chromium               # the gallery test: a local HTTP server and a headless browser
  parallel                       # render-parallel.sh: GNU parallel runs a scene's parts (here or over ssh)
)
if [ "${1:-}" = "--system" ]; then
  packages+=(
    slurm-wlm munge              # tests/system/slurm_test.sh: the documented job array on a one-node cluster
    openssh-server openssh-client  # tests/system/ssh_test.sh: render-parallel.sh --sshlogin to a local sshd
  )
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -q
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
