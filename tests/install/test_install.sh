#!/usr/bin/env bash
# ctest "install": installs this build into BUILD/test-install and uses it the way a C++ user
# does (docs/library.md):
#   1. every public header, the three libraries, the tool, the CMake package and mapf-core.pc
#      are installed, and nothing but headers under include/;
#   2. find_package(mapf) defines mapf::core / geometry / roadmaps whose dependencies are all
#      found by mapfConfig.cmake (tests/install/consumer);
#   3. examples/cpp configures and builds against the package in a fresh build folder, and
#      its programs solve and validate bundled problems;
#   4. examples/cpp/grid.cpp compiled alone with `pkg-config --cflags --libs mapf-core` links
#      and runs.
# Usage: test_install.sh SOURCE_DIR BUILD_DIR CXX_COMPILER [COMPILER_LAUNCHER]
set -euo pipefail
src=$1
build=$2
cxx=$3
launcher=${4:-}
prefix=$build/test-install
work=$build/test-install-work

fail() {
  echo "test_install: $*" >&2
  exit 1
}
# Runs a command with its output in a log; on failure prints the log and fails.
logged() {
  local log=$work/$1.log
  shift
  "$@" >"$log" 2>&1 || { cat "$log" >&2; fail "failed: $*"; }
}

rm -rf "$prefix" "$work"
mkdir -p "$work"

# 1. What is installed.
logged install cmake --install "$build" --prefix "$prefix"
for dir in lib/mapf geometry/mapf roadmaps/mapf; do
  while IFS= read -r header; do
    installed=$prefix/include/mapf/${header#"$src/$dir/"}
    [ -f "$installed" ] || fail "not installed: ${installed#"$prefix/"} (from ${header#"$src/"})"
  done < <(find "$src/$dir" -name '*.hpp')
done
others=$(find "$prefix/include" -type f ! -name '*.hpp')
[ -z "$others" ] || fail "not headers, installed under include/: $others"
for file in lib/libmapf_core.a lib/libmapf_geometry.a lib/libmapf_roadmaps.a \
            lib/cmake/mapf/mapfConfig.cmake lib/cmake/mapf/mapfConfigVersion.cmake \
            lib/pkgconfig/mapf-core.pc; do
  [ -f "$prefix/$file" ] || fail "not installed: $file"
done
[ -x "$prefix/bin/mapf" ] || fail "not installed: bin/mapf"
logged tool "$prefix/bin/mapf" solve --help

# Warnings are errors in the examples (documentation must compile cleanly).
warnings=(-Wall -Wextra -Wpedantic -Werror)
cmake_args=(-DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx"
            -DCMAKE_CXX_FLAGS="${warnings[*]}")
[ -n "$launcher" ] && cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")

# 2. The package's targets and their dependencies.
logged package cmake -S "$src/tests/install/consumer" -B "$work/consumer" "${cmake_args[@]}"

# 3. The examples, built as a user builds them.
logged examples-configure cmake -S "$src/examples/cpp" -B "$work/examples" "${cmake_args[@]}"
logged examples-build cmake --build "$work/examples" -j2
cd "$work"
expect_success() {  # NAME PATTERN COMMAND...: exit status 0 and a matching line
  local name=$1 pattern=$2
  shift 2
  "$@" >"$name.out" 2>"$name.err" || { cat "$name.out" "$name.err" >&2; fail "failed: $*"; }
  grep -Eq "$pattern" "$name.out" || { cat "$name.out" >&2; fail "unexpected output: $*"; }
}
expect_success grid '^status solved agents 20 soc [0-9.]+ makespan [0-9.]+ valid yes$' \
  "$work/examples/grid"
expect_success grid-cbs '^status solved agents 6 soc [0-9.]+ makespan [0-9.]+ valid yes$' \
  "$work/examples/grid" "$src/data/maps/empty-8-8.map" "$src/data/scen/empty-8-8-random-1.scen" 6 cbs
expect_success tour '^tour: every plan is valid$' "$work/examples/tour" "$src/data" "$work"
expect_success fleet '^status solved agents 3 soc [0-9.]+ valid yes$' "$work/examples/fleet"
expect_success fleet-3d '^status solved agents 2 soc [0-9.]+ valid yes$' \
  "$work/examples/fleet" "$src/data/scenes/shelves_3d.yaml"
# Bad input: one line naming the file, exit status 2.
status=0
"$work/examples/fleet" "$work/no-such-scene.yaml" >/dev/null 2>fleet-bad.err || status=$?
[ "$status" -eq 2 ] && grep -q "no-such-scene.yaml" fleet-bad.err ||
  fail "fleet on a missing scene: exit status $status, $(cat fleet-bad.err)"

# 4. pkg-config.
flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs mapf-core) ||
  fail "pkg-config --cflags --libs mapf-core failed"
# shellcheck disable=SC2086  # the flags are words
logged pkg-config-build "$cxx" -std=c++17 "${warnings[@]}" -DMAPF_EXAMPLES_DATA="\"$src/data\"" \
  "$src/examples/cpp/grid.cpp" $flags -o "$work/grid-pkg-config"
expect_success grid-pkg-config '^status solved agents 20 soc [0-9.]+ makespan [0-9.]+ valid yes$' \
  "$work/grid-pkg-config"

echo "test_install: the installed package builds and runs the examples ($prefix)"
