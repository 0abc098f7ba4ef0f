#!/usr/bin/env bash
# tests/fuzz/run.sh SECONDS [TARGET...]: builds the fuzz targets with Clang in build-fuzz/
# (MAPF_FUZZ_BUILD overrides) and runs each (all when none is named) for SECONDS, two at a
# time under nice. Prints per target the executions, the seconds run and the findings (crash,
# leak, timeout, out of memory: their inputs are in BUILD/findings/TARGET/); exits 1 when
# any target has a finding, 2 on a usage or build error. The corpus grows in BUILD/corpus/.
set -uo pipefail
usage() { echo "usage: tests/fuzz/run.sh SECONDS [TARGET...]" >&2; exit 2; }
[[ ${1:-} =~ ^[0-9]+$ ]] || usage
seconds=$1
shift
src=$(cd "$(dirname "$0")/../.." && pwd)
here=$src/tests/fuzz
build=${MAPF_FUZZ_BUILD:-$src/build-fuzz}
all=(movingai_map movingai_scen instance plan_json plan_text graphml
     ccbs_map ccbs_task ccbs_config ccbs_log scene obj shape_spec bench_csv)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

mkdir -p "$build"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if ! { cmake -S "$src" -B "$build" -DCMAKE_CXX_COMPILER=/usr/bin/clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
         -DMAPF_FUZZ=ON -DMAPF_BUILD_TESTS=OFF -DMAPF_PYTHON=OFF "${launcher[@]}" >"$build/configure.log" 2>&1 &&
       nice -n 10 cmake --build "$build" -j2 --target mapf_fuzz >"$build/build.log" 2>&1; }; then
  tail -n 30 "$build/configure.log" "$build/build.log" 2>/dev/null >&2
  echo "run.sh: the fuzz build failed (logs: $build/configure.log, $build/build.log)" >&2
  exit 2
fi
rm -rf "$build/seeds"
bash "$here/collect_seeds.sh" "$build/seeds" || exit 2

# What a target's inputs are at most (bytes): room for the bundled roadmaps and logs in the
# XML targets, a few kB for the small text formats.
max_len() {
  case $1 in
    graphml | ccbs_map | ccbs_task | ccbs_log) echo 100000 ;;
    movingai_map | movingai_scen | instance | plan_json | plan_text | scene) echo 16384 ;;
    *) echo 4096 ;;
  esac
}
dicts() {
  case $1 in
    instance | plan_json) echo json.dict "$1.dict" ;;
    plan_text) echo plan_text.dict ;;
    graphml) echo xml.dict graphml.dict ;;
    ccbs_*) echo xml.dict ccbs.dict ;;
    movingai_*) echo movingai.dict ;;
    scene | obj) echo "$1.dict" ;;
    shape_spec) echo shape_spec.dict json.dict ;;
    bench_csv) echo bench_csv.dict ;;
  esac
}

run_one() {
  local t=$1 exe=$build/fuzz/fuzz_$1 start=$SECONDS
  mkdir -p "$build/corpus/$t" "$build/findings/$t" "$build/dicts"
  (cd "$here/dicts" && cat $(dicts "$t")) >"$build/dicts/$t.dict"
  local corpora=("$build/corpus/$t" "$build/seeds/$t")
  for d in "$here/seeds/$t" "$here/regressions/$t"; do [ -d "$d" ] && corpora+=("$d"); done
  # A hang of 10 s on an input of these sizes is a finding; so is a process above 2 GB.
  nice -n 10 "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len "$t")" \
    -dict="$build/dicts/$t.dict" -artifact_prefix="$build/findings/$t/" -print_final_stats=1 \
    "${corpora[@]}" >"$build/logs/$t.log" 2>&1
  echo $? >"$build/logs/$t.rc"
  echo $((SECONDS - start)) >"$build/logs/$t.seconds"
}

mkdir -p "$build/logs"
for t in "${targets[@]}"; do
  [ -x "$build/fuzz/fuzz_$t" ] || { echo "run.sh: no fuzz target $t (targets: ${all[*]})" >&2; exit 2; }
  rm -f "$build/logs/$t".{log,rc,seconds}
done
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge 2 ]; then wait -n; running=$((running - 1)); fi
  run_one "$t" &
  running=$((running + 1))
done
wait

status=0
printf '%-14s %12s %8s  %s\n' target executions seconds findings
for t in "${targets[@]}"; do
  log=$build/logs/$t.log
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}')
  secs=$(cat "$build/logs/$t.seconds" 2>/dev/null)
  findings=$(grep -oE '^(==[0-9]+==ERROR: [A-Za-z]+: [a-zA-Z-]+|SUMMARY: [A-Za-z]+: .*|.*Test unit written to .*|fuzz [a-z_]+: .*)' "$log" |
             head -n 4 | paste -sd ';' -)
  rc=$(cat "$build/logs/$t.rc" 2>/dev/null || echo '?')
  if [ "$rc" != 0 ]; then
    status=1
    [ -n "$findings" ] || findings="exit code $rc (see $log)"
  else
    findings=none
  fi
  printf '%-14s %12s %8s  %s\n' "$t" "${execs:-?}" "${secs:-?}" "$findings"
done
exit $status
