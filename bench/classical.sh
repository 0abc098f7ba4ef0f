#!/usr/bin/env bash
# The paper's protocol (Stern et al. 2019) on a fixed sample of classical MAPF: 5 random
# scenarios of six MovingAI maps, one solver, default rules (vertex, edge, swapping forbidden,
# stay at target, sum of costs). Not part of ctest.
#
#   bench/classical.sh [SOLVER] [TIME_LIMIT] [PARAM ...]     e.g. bench/classical.sh cbsh 10
#
# Environment: MAPF_BIN (default build/mapf), MAPF_DATA (the data folder, see bench/data-dir.sh;
# DATA, if set, is taken as MAPF_DATA), OUT (result folder, default bench-classical-SOLVER),
# JOBS (default 1), MAX_AGENTS (optional), MAPS (the map names, default the six above),
# SCENS (the random scenarios' numbers, default "1 2 3 4 5"; e.g. "6 7 8 9 10" to report on
# scenarios that were not tuned on),
# CBSH2RTC_BIN: path to a CBSH2-RTC binary built elsewhere; when set, the same instances are
# also run with it (by its own command line, CPU-time limit) and its solved counts printed.
set -euo pipefail
cd "$(dirname "$0")/.."
SOLVER=${1:-cbsh}
LIMIT=${2:-10}
shift $(( $# > 2 ? 2 : $# ))
MAPF_BIN=${MAPF_BIN:-build/mapf}
if [ -n "${DATA:-}" ]; then MAPF_DATA=$DATA; fi
. bench/data-dir.sh
DATA=$MAPF_DATA
OUT=${OUT:-bench-classical-$SOLVER}
JOBS=${JOBS:-1}
MAPS=${MAPS:-"random-32-32-20 room-32-32-4 maze-32-32-2 den312d warehouse-10-20-10-2-1 empty-32-32"}
SCENS=${SCENS:-"1 2 3 4 5"}
for m in $MAPS; do
  mapf_data_require "movingai/maps/$m.map"
  for i in $SCENS; do mapf_data_require "movingai/scen-random/$m-random-$i.scen"; done
done
mkdir -p "$OUT"
params=()
for p in "$@"; do params+=(--param "$p"); done
extra=()
[[ -n "${MAX_AGENTS:-}" ]] && extra+=(--max-agents "$MAX_AGENTS")
csvs=()
for m in $MAPS; do
  scens=()
  for i in $SCENS; do scens+=("$DATA/movingai/scen-random/$m-random-$i.scen"); done
  "$MAPF_BIN" bench --map "$DATA/movingai/maps/$m.map" --scen "${scens[@]}" --solver "$SOLVER" \
    --time-limit "$LIMIT" --jobs "$JOBS" --out "$OUT/$m.csv" --force "${params[@]}" "${extra[@]}" \
    > /dev/null
  csvs+=("$OUT/$m.csv")
done
echo "## $SOLVER, $LIMIT s per instance ($(nproc) cores, $(uname -m))"
"$MAPF_BIN" bench merge "${csvs[@]}" --out "$OUT/all.csv" --force --map-dir "$DATA/movingai/maps" \
  | grep '^|'

# Optional: CBSH2-RTC on the same instances (its README's command line), protocol by hand.
if [[ -n "${CBSH2RTC_BIN:-}" ]]; then
  echo
  echo "## CBSH2-RTC ($CBSH2RTC_BIN), $LIMIT s per instance"
  echo "| map | problems | solved | min | max |"
  echo "|:----|---------:|-------:|----:|----:|"
  tmp=$(mktemp -d)
  for m in $MAPS; do
    solved=0; lo=""; hi=0
    for i in $SCENS; do
      scen="$DATA/movingai/scen-random/$m-random-$i.scen"
      total=$(( $(wc -l < "$scen") - 1 ))
      best=0
      for (( k = 2; k <= total; k++ )); do
        [[ -n "${MAX_AGENTS:-}" && $k -gt $MAX_AGENTS ]] && break
        rm -f "$tmp/out.csv"
        "$CBSH2RTC_BIN" -m "$DATA/movingai/maps/$m.map" -a "$scen" -k "$k" -t "$LIMIT" \
          -o "$tmp/out.csv" > /dev/null 2>&1 || true
        # its CSV: runtime first, solution cost sixth; a cost < 0 means unsolved
        cost=$(tail -n 1 "$tmp/out.csv" 2>/dev/null | cut -d, -f6)
        if [[ -z "$cost" ]] || awk "BEGIN{exit !($cost < 0)}"; then break; fi
        best=$k; solved=$((solved + 1))
      done
      [[ -z "$lo" || $best -lt $lo ]] && lo=$best
      (( best > hi )) && hi=$best
    done
    echo "| $m | 5 | $solved | $lo | $hi |"
  done
  rm -rf "$tmp"
fi
