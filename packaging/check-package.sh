#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# packaging/check-package.sh FILE.deb...: checks the packages built by tools/package.sh (all four: pdm-station,
# libpdmcoreSOVERSION, libpdmcore-dev, python3-pdm).
#   1. lintian: no error, and every warning it still reports is explained in docs/packaging.md
#   2. the shipped desktop entry (desktop-file-validate) and AppStream metainfo (appstreamcli validate --no-net)
#   3. installs them on this machine (apt-get install ./FILE.deb...), then from an empty temporary directory
#      with a clean environment (no source tree, no PDM_* variables): both --version lines, the installed
#      `pdm validate` on an installed scenario, and `pdm-station --screenshot` offscreen on its default
#      scenario, which must give the same picture as naming /usr/share/pdm-station/scenarios/paper-10wp.json;
#      Debian's python3 imports pdm and plans paper-10 as `pdm plan --json` does; the shipped example
#      (/usr/share/doc/libpdmcore-dev/examples/embed) builds against /usr and prints the same JSON
#   4. removes the packages again (also when a check fails)
# Exit 0 when everything passed. Needs root or sudo for apt-get.
set -euo pipefail
usage() {
  echo "usage: packaging/check-package.sh pdm-station_*.deb libpdmcore*_*.deb libpdmcore-dev_*.deb python3-pdm_*.deb" >&2
  exit 2
}
[ "$#" -ge 1 ] || usage
debs=()
for f in "$@"; do
  [ -f "$f" ] || usage
  debs+=("$(realpath "$f")")
done
deb=""   # pdm-station's
for f in "${debs[@]}"; do
  [[ "$(basename "$f")" == pdm-station_* ]] && deb="$f"
done
[ -n "$deb" ] || usage
packages=()
for f in "${debs[@]}"; do packages+=("$(dpkg-deb --field "$f" Package)"); done
repo="$(cd "$(dirname "$0")/.." && pwd)"
bash "$repo/packaging/install-tool-deps.sh" package >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

work="$(mktemp -d)"
installed=0
cleanup() {
  if [ "$installed" -eq 1 ]; then
    echo "== removing ${packages[*]}"
    DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get remove -y -qq --purge "${packages[@]}" >/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "check-package: FAILED: $*" >&2
  exit 1
}

echo "== packages"
for f in "${debs[@]}"; do
  dpkg-deb --field "$f" Package Version Architecture Installed-Size Depends Recommends Suggests
  echo "size: $(stat -c %s "$f") bytes"
done

echo "== lintian"
lintian_out="$work/lintian.txt"
status=0
lintian --display-level '>=info' --fail-on error "${debs[@]}" >"$lintian_out" 2>&1 || status=$?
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

echo "== install (apt-get install ./FILE.deb...)"
local_debs=()
for f in "${debs[@]}"; do
  cp "$f" "$work/"
  local_debs+=("./$(basename "$f")")
done
installed=1
(cd "$work" && DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${local_debs[@]}")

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

# The embeddable core, used as a stranger would: what `pdm plan --json` prints, wall_s aside.
scenario=/usr/share/pdm-station/scenarios/paper-10wp.json
same_plan() {  # same_plan WHAT FILE: FILE holds the JSON `pdm plan` prints for the scenario
  "${clean_env[@]}" /usr/bin/python3 -c '
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for j in (a, b):
    j.pop("wall_s")
sys.exit(0 if a == b else 1)' "$2" "$run_dir/cli.json" || fail "$1 does not print what pdm plan --json prints"
}
"${clean_env[@]}" pdm plan "$scenario" --json >"$run_dir/cli.json" || fail "pdm plan"
if [[ " ${packages[*]} " == *" python3-pdm "* ]]; then
  echo "== python3: import pdm"
  "${clean_env[@]}" /usr/bin/python3 -c 'import pdm, sys; print("pdm", pdm.__version__, pdm.__file__)
print(pdm.plan(pdm.load_scenario(sys.argv[1])).to_json())' "$scenario" >"$run_dir/python.out" ||
    fail "python3 -c 'import pdm'"
  head -1 "$run_dir/python.out"
  [[ "$(head -1 "$run_dir/python.out")" == "pdm $(pdm --version | cut -d' ' -f2) /usr/lib/python3/dist-packages/"* ]] ||
    fail "the installed module is not /usr/lib/python3/dist-packages/pdm* of the same version"
  tail -n +2 "$run_dir/python.out" >"$run_dir/python.json"
  same_plan "pdm.plan" "$run_dir/python.json"
  echo "pdm.plan prints what pdm plan --json prints"
fi
if [[ " ${packages[*]} " == *" libpdmcore-dev "* ]]; then
  echo "== C++: the shipped example against /usr (find_package(PdmCore CONFIG))"
  cp -r /usr/share/doc/libpdmcore-dev/examples/embed "$run_dir/embed"
  "${clean_env[@]}" cmake -S "$run_dir/embed" -B "$run_dir/embed-build" >/dev/null || fail "configure examples/embed"
  "${clean_env[@]}" cmake --build "$run_dir/embed-build" >/dev/null || fail "build examples/embed"
  "${clean_env[@]}" "$run_dir/embed-build/pdm-embed-example" "$scenario" >"$run_dir/embed.json" ||
    fail "pdm-embed-example"
  same_plan "pdm-embed-example" "$run_dir/embed.json"
  echo "pdm-embed-example prints what pdm plan --json prints"
fi
cd /
echo "== all package checks passed"
