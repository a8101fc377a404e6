#!/usr/bin/env bash
# One-step setup from a fresh clone: installs the Debian 12 packages (as root, idempotent),
# configures and builds polydem (Release) in build/. Warnings are errors when CI=true.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
werror=OFF
[[ "${CI:-}" == true ]] && werror=ON
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPOLYDEM_WERROR="$werror" >/dev/null
cmake --build build -j"$(nproc)"
