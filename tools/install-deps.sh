#!/usr/bin/env bash
# Installs exactly the Debian 12 packages polydem needs to build and test (git: the version hash
# in the banner; python3: the command-line tests' JSON checks).
# Idempotent, non-interactive; run as root. Skips apt entirely when everything is present.
set -euo pipefail
packages=(
  build-essential cmake git
  openmpi-bin libopenmpi-dev libhdf5-openmpi-dev
  libeigen3-dev libmetis-dev libgtest-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev libqhull-dev voro++-dev
  libfmt-dev librandom123-dev
  python3 python3-h5py python3-numpy python3-matplotlib
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
if [[ $(id -u) -ne 0 ]]; then
  echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
