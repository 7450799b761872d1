#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the Debian packages: a Release build (the `package` preset, prefix /usr, Debian's hardening flags
# from dpkg-buildflags), installed into a staging tree per component by CPack's DEB generator, Depends from
# dpkg-shlibdeps. Writes exactly the four packages below into build/package/ and prints their paths on stdout,
# one per line:
#   pdm-station_VERSION_ARCH.deb       the programs, their data and docs
#   libpdmcoreSOVERSION_VERSION_ARCH.deb  the shared library libpdmcore
#   libpdmcore-dev_VERSION_ARCH.deb    its headers and CMake package
#   python3-pdm_VERSION_ARCH.deb       the Python module
# Check them with packaging/check-package.sh. Works from any directory.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== dependencies" >&2
bash packaging/install-deps.sh >&2
bash packaging/install-tool-deps.sh package >&2

# Debian's build flags, all hardening on (PIE, stack protector, fortify, relro, bindnow); the source path is
# mapped away (-ffile-prefix-map) so that no file in the package names the tree it was built in.
export DEB_BUILD_MAINT_OPTIONS="hardening=+all"
cppflags="$(dpkg-buildflags --get CPPFLAGS)"
cxxflags="$(dpkg-buildflags --get CXXFLAGS)"
ldflags="$(dpkg-buildflags --get LDFLAGS)"

# Reproducible dates (help2man's man page date, the changelog): the last commit's time.
SOURCE_DATE_EPOCH="$(git log -1 --format=%ct 2>/dev/null || date +%s)"
export SOURCE_DATE_EPOCH

echo "== configure (cmake --preset package)" >&2
cmake --preset package -DCMAKE_CXX_FLAGS="$cppflags $cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$ldflags" -DCMAKE_MODULE_LINKER_FLAGS="$ldflags" >&2
echo "== build (cmake --build --preset package)" >&2
cmake --build --preset package -j "${PDM_JOBS:-2}" >&2   # 2 cores, shared

echo "== package (cpack -G DEB)" >&2
staging=build/package-build/cpack
rm -rf "$staging" build/package
mkdir -p build/package
(cd build/package-build && cpack -G DEB -B "$PWD/cpack") >&2
shopt -s nullglob
# The library's ldconfig runs through its trigger (packaging/triggers); CPack 3.25 adds postinst and postrm
# scripts that call ldconfig as well, which Debian no longer wants (lintian: maintscript-calls-ldconfig).
for lib in "$staging"/libpdmcore[0-9]*_*.deb; do
  unpacked="$staging/unpacked"
  rm -rf "$unpacked"
  dpkg-deb -R "$lib" "$unpacked"
  rm -f "$unpacked/DEBIAN/postinst" "$unpacked/DEBIAN/postrm"
  dpkg-deb --root-owner-group -Zgzip -b "$unpacked" "$lib" >/dev/null
  rm -rf "$unpacked"
done
debs=()
for name in pdm-station 'libpdmcore[0-9]*' libpdmcore-dev python3-pdm; do
  found=("$staging"/${name}_*.deb)
  if [ "${#found[@]}" -ne 1 ]; then
    echo "package: expected one ${name}_*.deb in $staging, found ${#found[@]}" >&2
    exit 1
  fi
  debs+=("${found[0]}")
done
for deb in "${debs[@]}"; do
  mv "$deb" build/package/
  deb="build/package/$(basename "$deb")"
  echo "== wrote $deb" >&2
  dpkg-deb --info "$deb" | sed -n '/Package:/,$p' >&2
done
for deb in "${debs[@]}"; do echo "build/package/$(basename "$deb")"; done
