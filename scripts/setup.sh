#!/usr/bin/env bash
# Installs LF's Debian 12 build dependencies; safe to run again (skips when all are present).
set -euo pipefail
packages=(build-essential cmake ninja-build pkg-config
  libboost-dev libeigen3-dev liboctomap-dev libfcl-dev
  cyclonedds-dev cyclonedds-tools libsqlite3-dev libgtest-dev
  nlohmann-json3-dev libnanoflann-dev
  clang-16 libfuzzer-16-dev
  openssl iproute2
  chromium chromium-driver python3-selenium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
else
  echo "setup: all packages present"
fi
