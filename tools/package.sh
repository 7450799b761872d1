#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the Debian package: a Release build (the `package` preset, prefix /usr, Debian's hardening flags
# from dpkg-buildflags), installed into a staging tree by CPack's DEB generator, Depends from dpkg-shlibdeps.
# Writes exactly one file, build/package/pdm-station_VERSION_ARCH.deb, and prints its path on stdout.
# Check it with packaging/check-package.sh. Works from any directory.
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
cmake --preset package -DCMAKE_CXX_FLAGS="$cppflags $cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" >&2
echo "== build (cmake --build --preset package)" >&2
cmake --build --preset package -j "${PDM_JOBS:-2}" >&2   # 2 cores, shared

echo "== package (cpack -G DEB)" >&2
staging=build/package-build/cpack
rm -rf "$staging" build/package
mkdir -p build/package
(cd build/package-build && cpack -G DEB -B "$PWD/cpack") >&2
shopt -s nullglob
debs=("$staging"/pdm-station_*.deb)
if [ "${#debs[@]}" -ne 1 ]; then
  echo "package: expected one pdm-station_*.deb in $staging, found ${#debs[@]}" >&2
  exit 1
fi
mv "${debs[0]}" build/package/
deb="build/package/$(basename "${debs[0]}")"
echo "== wrote $deb" >&2
dpkg-deb --info "$deb" | sed -n '/Package:/,$p' >&2
echo "$deb"
