#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# packaging/check-package.sh FILE.deb: checks a package built by tools/package.sh.
#   1. lintian: no error, and every warning it still reports is explained in docs/packaging.md
#   2. the shipped desktop entry (desktop-file-validate) and AppStream metainfo (appstreamcli validate --no-net)
#   3. installs it on this machine (apt-get install ./FILE.deb), then from an empty temporary directory with
#      a clean environment (no source tree, no PDM_* variables): both --version lines, the installed
#      `pdm validate` on an installed scenario, and `pdm-station --screenshot` offscreen on its default
#      scenario, which must give the same picture as naming /usr/share/pdm-station/scenarios/paper-10wp.json
#   4. removes the package again (also when a check fails)
# Exit 0 when everything passed. Needs root or sudo for apt-get.
set -euo pipefail
if [ "$#" -ne 1 ] || [ ! -f "$1" ]; then
  echo "usage: packaging/check-package.sh FILE.deb" >&2
  exit 2
fi
deb="$(realpath "$1")"
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/packaging/install-tool-deps.sh" package >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

work="$(mktemp -d)"
installed=0
cleanup() {
  if [ "$installed" -eq 1 ]; then
    echo "== removing pdm-station"
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get remove -y -qq --purge pdm-station >/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "check-package: FAILED: $*" >&2
  exit 1
}

echo "== package"
dpkg-deb --field "$deb" Package Version Architecture Installed-Size Depends
echo "size: $(stat -c %s "$deb") bytes"

echo "== lintian"
lintian_out="$work/lintian.txt"
status=0
lintian --display-level '>=info' --fail-on error "$deb" >"$lintian_out" 2>&1 || status=$?
cat "$lintian_out"
[ "$status" -eq 0 ] || fail "lintian reports errors (exit $status)"
doc="$repo/docs/packaging.md"
while read -r tag; do
  grep -q -- "$tag" "$doc" || fail "lintian warning $tag is not explained in docs/packaging.md"
done < <(sed -n 's/^W: [^ ]*: \([^ ]*\).*/\1/p' "$lintian_out" | sort -u)

echo "== desktop entry and AppStream metainfo, as shipped"
mkdir -p "$work/root"
dpkg-deb -x "$deb" "$work/root"
desktop-file-validate "$work/root/usr/share/applications/pdm-station.desktop"
appstreamcli validate --no-net --pedantic "$work/root/usr/share/metainfo/io.github.pdm_station.metainfo.xml"

echo "== install (apt-get install ./$(basename "$deb"))"
cp "$deb" "$work/"
installed=1
(cd "$work" && DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "./$(basename "$deb")")

echo "== installed programs, from an empty directory with a clean environment"
run_dir="$work/run"
mkdir -p "$run_dir/home"
clean_env=(env -i "PATH=/usr/bin:/bin" "HOME=$run_dir/home" "LANG=C.UTF-8" "QT_QPA_PLATFORM=offscreen")
cd "$run_dir"
for program in pdm pdm-station; do
  [ "$(command -v "$program")" = "/usr/bin/$program" ] || fail "$program is not /usr/bin/$program"
  line="$("${clean_env[@]}" "$program" --version)" || fail "$program --version exits non-zero"
  echo "$line"
  [[ "$line" =~ ^$program\ [0-9]+\.[0-9]+\.[0-9]+ ]] || fail "$program --version printed '$line'"
  [ -f "/usr/share/man/man1/$program.1.gz" ] || fail "no man page $program(1)"
done
"${clean_env[@]}" pdm validate /usr/share/pdm-station/scenarios/paper-10wp.json || fail "pdm validate"
"${clean_env[@]}" pdm-station --plan beam --screenshot "$run_dir/station.png" || fail "pdm-station --screenshot"
shot="$(file "$run_dir/station.png")"
echo "$shot"
[[ "$shot" == *"PNG image data, 1400 x 900"* ]] || fail "screenshot"
# The default scenario is the installed one: without --plan (whose panel shows the elapsed time) the window
# is byte for byte the one with that file named; an empty mission gives another picture.
"${clean_env[@]}" pdm-station --screenshot "$run_dir/default.png" || fail "pdm-station --screenshot"
"${clean_env[@]}" pdm-station /usr/share/pdm-station/scenarios/paper-10wp.json \
  --screenshot "$run_dir/named.png" || fail "pdm-station SCENARIO --screenshot"
cmp -s "$run_dir/default.png" "$run_dir/named.png" ||
  fail "the default scenario is not /usr/share/pdm-station/scenarios/paper-10wp.json"
echo "default scenario: /usr/share/pdm-station/scenarios/paper-10wp.json (same screenshot as naming it)"
cd /
echo "== all package checks passed"
