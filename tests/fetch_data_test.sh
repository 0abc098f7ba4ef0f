#!/usr/bin/env bash
# bench/fetch-data.sh against a file:// mirror made from the bundled sample (data/benchmarks),
# with a manifest restricted to the sample's files: it must lay them out byte for byte; then,
# with one file of the mirror corrupted (and, separately, one missing), it must fail naming
# that file and leave DEST without any of the data.
#
# The mirror's archives have the internal layout of the official ones:
#   movingai/mapf-map.zip           the .map files at its top level (what `unzip mapf-map.zip
#                                   -d maps` scripts in the field assume; assumed, not seen)
#   movingai/mapf-scen-random.zip   a folder scen-random/ of .scen files (as those scripts
#                                   assume: `unzip mapf-scen-random.zip && mv scen-random ...`)
#   ccbs/master.zip                 GitHub's archive of PathPlanning/Continuous-CBS: one top
#                                   folder Continuous-CBS-master/ with Examples/*.xml and
#                                   Instances/<set>.zip (seen in the repository): the files of
#                                   den520d_random.zip sit in a folder den520d_random/, those of
#                                   the other grid sets at the zip's top level, and roadmaps.zip
#                                   has the folders sparse/ and dense/.
# fetch-data.sh finds the MovingAI files by name wherever they are in the zip, so the first
# assumption does not matter much. Usage: tests/fetch_data_test.sh [REPOSITORY]
set -euo pipefail
repo=$(cd "${1:-$(dirname "$0")/..}" && pwd)
sample=$repo/data/benchmarks
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The restricted manifest: the full manifest's lines for the files of the sample.
(cd "$sample" && find movingai ccbs -type f | LC_ALL=C sort) > "$tmp/sample-files"
awk 'NR == FNR { want[$0] = 1; next } ($2 in want)' "$tmp/sample-files" \
  "$repo/bench/data-manifest.sha256" > "$tmp/manifest"
[ "$(wc -l < "$tmp/manifest")" -eq "$(wc -l < "$tmp/sample-files")" ] ||
  fail "some bundled files are not in bench/data-manifest.sha256"
[ "$(wc -l < "$tmp/manifest")" -ge 40 ] || fail "the sample has too few files"

# make_mirror DIR [CORRUPT_PATH [MISSING_PATH]]: the three archives from the sample, with the
# file CORRUPT_PATH (relative to the sample) changed by one byte and MISSING_PATH left out.
make_mirror() {
  python3 - "$sample" "$1" "${2:-}" "${3:-}" <<'EOF'
import io, os, sys, zipfile

sample, mirror, corrupt, missing = sys.argv[1:5]

def content(rel):
    data = open(os.path.join(sample, rel), "rb").read()
    if rel == corrupt:
        data = data[:-1] + bytes([data[-1] ^ 1])
    return data

def files(folder):
    for d, _, names in os.walk(os.path.join(sample, folder)):
        for n in sorted(names):
            rel = os.path.relpath(os.path.join(d, n), sample)
            if rel != missing:
                yield rel

def zip_bytes(members):  # members: (name in zip, bytes)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in members:
            z.writestr(name, data)
    return buf.getvalue()

os.makedirs(os.path.join(mirror, "movingai"))
os.makedirs(os.path.join(mirror, "ccbs"))
with open(os.path.join(mirror, "movingai", "mapf-map.zip"), "wb") as f:
    f.write(zip_bytes((os.path.basename(r), content(r)) for r in files("movingai/maps")))
with open(os.path.join(mirror, "movingai", "mapf-scen-random.zip"), "wb") as f:
    f.write(zip_bytes(("scen-random/" + os.path.basename(r), content(r))
                      for r in files("movingai/scen-random")))

top = "Continuous-CBS-master/"
members = [(top + "README.md", b"Continuous CBS\n")]  # not in the manifest: left out
members += [(top + r[len("ccbs/"):], content(r)) for r in files("ccbs/Examples")]
instances = os.path.join(sample, "ccbs", "Instances")
for s in sorted(os.listdir(instances)):
    if s == "roadmaps":
        inner = [(os.path.relpath(r, "ccbs/Instances/roadmaps"), content(r))
                 for r in files("ccbs/Instances/roadmaps")]
    else:
        # map.repaired.xml is not shipped upstream: fetch-data.sh makes it from map.xml.
        prefix = s + "/" if s == "den520d_random" else ""
        inner = [(prefix + os.path.basename(r), content(r))
                 for r in files("ccbs/Instances/" + s) if not r.endswith("map.repaired.xml")]
    members.append((top + "Instances/" + s + ".zip", zip_bytes(inner)))
with open(os.path.join(mirror, "ccbs", "master.zip"), "wb") as f:
    f.write(zip_bytes(members))
EOF
}

fetch() {  # MIRROR DEST: runs fetch-data.sh; its stderr goes to DEST.log
  MAPF_MOVINGAI_URL="file://$1/movingai" MAPF_CCBS_URL="file://$1/ccbs/master.zip" \
    "$repo/bench/fetch-data.sh" --manifest "$tmp/manifest" "$2" 2> "$2.log"
}

# 1. An intact mirror: every file of the sample arrives byte for byte, nothing else.
make_mirror "$tmp/mirror"
fetch "$tmp/mirror" "$tmp/dest" || { cat "$tmp/dest.log" >&2; fail "fetch from the intact mirror"; }
while read -r rel; do
  cmp -s "$sample/$rel" "$tmp/dest/$rel" || fail "$rel differs from the sample or is missing"
done < "$tmp/sample-files"
(cd "$tmp/dest" && find . -mindepth 1 \( -type f -o -name '.fetch-data.*' \) | LC_ALL=C sort |
  sed 's|^\./||') > "$tmp/dest-files"
cmp -s "$tmp/dest-files" "$tmp/sample-files" || fail "DEST holds other files than the manifest's"
grep -q "$(wc -l < "$tmp/manifest") files checked" "$tmp/dest.log" || fail "no summary line"

# 2. A second fetch into the same DEST refuses to mix sets.
if fetch "$tmp/mirror" "$tmp/dest"; then fail "fetched over existing data"; fi
grep -q "exists already" "$tmp/dest.log" || fail "no 'exists already' message"

# expect_refusal NAME MESSAGE CORRUPT MISSING: a mirror with CORRUPT changed or MISSING left
# out must fail, name the file, and leave no data in DEST.
expect_refusal() {
  make_mirror "$tmp/mirror-$1" "$3" "$4"
  mkdir "$tmp/dest-$1"
  if fetch "$tmp/mirror-$1" "$tmp/dest-$1"; then fail "$1: fetch succeeded"; fi
  local named=$3$4
  grep -q "^fetch-data: $named: $2" "$tmp/dest-$1.log" ||
    { cat "$tmp/dest-$1.log" >&2; fail "$1: no message naming $named"; }
  [ -z "$(ls -A "$tmp/dest-$1")" ] || fail "$1: DEST is not empty: $(ls -A "$tmp/dest-$1")"
}
expect_refusal map "SHA-256" movingai/maps/random-32-32-10.map ""
expect_refusal task "SHA-256" ccbs/Instances/den520d_random/den520d-random-17.xml ""
expect_refusal scen "missing" "" movingai/scen-random/empty-16-16-random-3.scen

# 3. A download that fails (no such file in the mirror) is a clear error, DEST untouched.
if MAPF_MOVINGAI_URL="file://$tmp/nowhere" MAPF_CCBS_URL="file://$tmp/mirror/ccbs/master.zip" \
  "$repo/bench/fetch-data.sh" --manifest "$tmp/manifest" "$tmp/dest-none" 2> "$tmp/none.log"; then
  fail "fetch from a missing mirror succeeded"
fi
grep -q "mapf-map.zip: download failed" "$tmp/none.log" || fail "no download failure message"
[ ! -e "$tmp/dest-none" ] || fail "a failed fetch left DEST behind"

echo "fetch-data: 6 checks passed"
