#!/bin/sh
# Roadmap benchmark: for every bundled scene (data/scenes/*.yaml) and every OMPL planner
# (prm, prmstar, lazyprm, spars2), the roadmap's build time and size, then CCBS's solve time
# and sum of costs on that roadmap.
# Usage: bench/roadmaps.sh [VERTICES [SEED [TIME_LIMIT]]]   (defaults 200, 1, 30)
# Environment: MAPF_BIN, the mapf binary (default build/mapf, built in Release first).
# Prints a Markdown table. Build times include adding the agents' starts and goals.
set -e
cd "$(dirname "$0")/.."
vertices=${1:-200}
seed=${2:-1}
limit=${3:-30}
if [ -z "${MAPF_BIN:-}" ]; then
  MAPF_BIN=build/mapf
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --target mapf -j2 >/dev/null
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

echo "roadmaps: --vertices $vertices --seed $seed; ccbs time limit $limit s"
echo
echo "| scene | planner | build s | vertices | edges | ccbs | solve s | soc |"
echo "|---|---|---:|---:|---:|---|---:|---:|"
for scene in data/scenes/*.yaml; do
  name=$(basename "$scene" .yaml)
  for planner in prm prmstar lazyprm spars2; do
    rm_file="$tmp/$name-$planner.graphml"
    # "roadmap (prm): V vertices (N from the planner), E edges, disc radius R, T s"
    line=$("$MAPF_BIN" roadmap build "$scene" --planner "$planner" --vertices "$vertices" \
             --seed "$seed" -o "$rm_file" 2>/dev/null | head -1) || true
    v=$(echo "$line" | sed -n 's/^roadmap ([a-z0-9]*): \([0-9]*\) vertices.*/\1/p')
    e=$(echo "$line" | sed -n 's/.*, \([0-9]*\) edges,.*/\1/p')
    t=$(echo "$line" | sed -n 's/.*, \([0-9.]*\) s.*/\1/p')
    stats=$("$MAPF_BIN" solve --scene "$scene" --roadmap "$rm_file" --solver ccbs \
              --time-limit "$limit" --stats-json 2>/dev/null) || true
    status=$(echo "$stats" | sed -n 's/.*"status": *"\([a-z]*\)".*/\1/p')
    rt=$(echo "$stats" | sed -n 's/.*"runtime_s": *\([0-9.e+-]*\).*/\1/p')
    soc=$(echo "$stats" | sed -n 's/.*"soc": *\([0-9.e+-]*\).*/\1/p')
    printf '| %s | %s | %s | %s | %s | %s | %.3f | %s |\n' "$name" "$planner" "$t" "$v" "$e" \
      "${status:-error}" "${rt:-0}" "${soc:--}"
  done
done
