#!/usr/bin/env bash
# Installs the Debian 12 packages MacroCrash needs, only those that are missing (safe to re-run).
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config libeigen3-dev libyaml-cpp-dev
          nlohmann-json3-dev libcli11-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
          libnlopt-dev libspectra-dev
          python3   # python3: the command-line tests check JSON and CSV outputs with it
          libjs-three)  # three.js, inlined into `macrocrash report` for its 3-D view
if [[ "${MACROCRASH_WITH_VTK:-0}" == 1 ]]; then packages+=(python3-vtk9); fi
# The report's browser test opens the reports in headless Chromium.
if [[ "${MACROCRASH_WITH_BROWSER:-0}" == 1 ]]; then packages+=(chromium); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO=sudo; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
