#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs every Debian (bookworm) package that PDM Station needs to build, test and benchmark.
# Idempotent: when every package is already installed it changes nothing and calls no package manager.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  qt6-base-dev qt6-base-dev-tools qt6-svg-dev qt6-qpa-plugins libqt6svg6
  libqcustomplot-dev
  libeigen3-dev libsundials-dev nlohmann-json3-dev libgeographiclib-dev libcli11-dev libboost-math-dev
  libceres-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  locales xvfb xauth fonts-dejavu-core
  pybind11-dev python3-dev python3-numpy python3-pytest
)

bash "$(dirname "$0")/apt-install-missing.sh" install-deps "${packages[@]}"

# The export tests run under a comma-decimal locale; generate it once.
if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf8$'; then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  if ! grep -q '^de_DE.UTF-8 UTF-8' /etc/locale.gen 2>/dev/null; then
    echo 'de_DE.UTF-8 UTF-8' | "${sudo_cmd[@]}" tee -a /etc/locale.gen >/dev/null
  fi
  "${sudo_cmd[@]}" locale-gen >/dev/null
fi
