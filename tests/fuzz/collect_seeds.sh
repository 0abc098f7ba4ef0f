#!/usr/bin/env bash
# tests/fuzz/collect_seeds.sh OUT: the seed corpus of every fuzz target, from the files under
# data/ and tests/data/ that its reader reads, copied to OUT/<target>/ (named by their path).
# Files larger than 100 kB are left out: libFuzzer would cut them at -max_len anyway. The
# hand-made seeds in tests/fuzz/seeds/<target>/ and the reproducers in
# tests/fuzz/regressions/<target>/ are not copied; run.sh passes those folders as they are.
set -euo pipefail
out=${1:?usage: collect_seeds.sh OUT}
cd "$(dirname "$0")/../.."

# files EXT [GREP]: the data files ending in .EXT (and holding GREP, when given).
files() {
  find data tests/data -type f -name "*.$1" -size -100k | sort | while read -r f; do
    if [ -z "${2:-}" ] || grep -q -- "$2" "$f"; then echo "$f"; fi
  done
}

# seed TARGET FILE...: copies the files to OUT/TARGET/.
seed() {
  local target=$1
  shift
  mkdir -p "$out/$target"
  for f in "$@"; do cp "$f" "$out/$target/${f//\//_}"; done
}

seed movingai_map $(files map)
seed movingai_scen $(files scen)
seed instance $(files json '"agents"' | xargs grep -lE '"(map|roadmap)"')
seed plan_json $(files json '"path"')
seed plan_text $(files txt 'solution=')
seed graphml $(files graphml) $(files xml '<graphml')
seed ccbs_map $(files xml '<grid')
seed ccbs_task $(files xml '<agent')
seed ccbs_config $(files xml '<algorithm>')
seed ccbs_log $(files xml '<log>')
seed scene $(files yaml)
seed obj $(files obj)
# Shape descriptions and bench result CSVs: the hand-made seeds only.
mkdir -p "$out/shape_spec" "$out/bench_csv"
