# The benchmark data folder of the scripts in bench/. Source it (POSIX sh) after `cd` to the
# repository root; it sets and exports MAPF_DATA, a folder with the layout of the full sets
# (movingai/maps, movingai/scen-random, ccbs/Examples, ccbs/Instances):
#   1. MAPF_DATA when it is set;
#   2. else ../shared/data (beside the repository) when that folder exists;
#   3. else data/benchmarks, the small sample bundled for the tests (only the files they read).
# It says on stderr which folder it took. bench/fetch-data.sh DEST downloads the full sets.
if [ -n "${MAPF_DATA:-}" ]; then
  mapf_data_why="MAPF_DATA"
elif [ -d ../shared/data ]; then
  MAPF_DATA=../shared/data
  mapf_data_why="../shared/data exists"
else
  MAPF_DATA=data/benchmarks
  mapf_data_why="the bundled sample, only the files the tests read; bench/fetch-data.sh DEST"
  mapf_data_why="$mapf_data_why downloads the full sets, then MAPF_DATA=DEST"
fi
if [ ! -d "$MAPF_DATA" ]; then
  echo "bench: MAPF_DATA=$MAPF_DATA is not a folder" >&2
  exit 2
fi
MAPF_DATA=$(cd "$MAPF_DATA" && pwd)
export MAPF_DATA
echo "bench: data from $MAPF_DATA ($mapf_data_why)" >&2

# mapf_data_require FILE...: exits 2 naming the first FILE (under MAPF_DATA) that is missing.
mapf_data_require() {
  for mapf_data_file in "$@"; do
    if [ ! -e "$MAPF_DATA/$mapf_data_file" ]; then
      echo "bench: $MAPF_DATA/$mapf_data_file: no such file (bench/fetch-data.sh DEST downloads" \
        "the full sets; then run with MAPF_DATA=DEST)" >&2
      exit 2
    fi
  done
}
