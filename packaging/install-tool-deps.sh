#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian (bookworm) packages that only the separate hardening and packaging scripts need, so
# that packaging/install-deps.sh (the CI build) stays lean. Usage: install-tool-deps.sh fuzz|tsan|package|campaign|slurm...
#   fuzz     clang 14 with libFuzzer and its sanitizer runtimes (tools/fuzz.sh)
#   tsan     gcc's ThreadSanitizer runtime (tools/tsan.sh)
#   package  the .deb build and its checks: dpkg-shlibdeps, fakeroot, help2man for the man pages, lintian,
#            desktop-file-validate, appstreamcli (tools/package.sh, packaging/check-package.sh)
#   campaign GNU parallel for tools/campaign-parallel.sh (which falls back to xargs -P without it)
#   slurm    Slurm and MUNGE for tools/slurm-check.sh (a single-node cluster that runs the campaign array)
# Idempotent: when every package is already installed it changes nothing and calls no package manager.
set -euo pipefail

packages=()
for set in "$@"; do
  case "$set" in
    fuzz) packages+=(clang-14 libclang-rt-14-dev) ;;
    tsan) packages+=(libtsan2) ;;
    package) packages+=(dpkg-dev fakeroot file help2man lintian desktop-file-utils appstream) ;;
    campaign) packages+=(parallel) ;;
    slurm) packages+=(slurm-wlm munge) ;;
    *)
      echo "install-tool-deps: unknown set '$set' (fuzz, tsan, package, campaign, slurm)" >&2
      exit 2
      ;;
  esac
done

bash "$(dirname "$0")/apt-install-missing.sh" install-tool-deps "${packages[@]}"
