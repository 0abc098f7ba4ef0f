#!/usr/bin/env bash
# Downloads the full public benchmark sets from their official locations and lays them out as
# the benchmark scripts expect (bench/data-dir.sh):
#   DEST/movingai/maps/*.map          MovingAI mapf-map.zip (Stern et al. 2019)
#   DEST/movingai/scen-random/*.scen  MovingAI mapf-scen-random.zip
#   DEST/ccbs/Examples/...            Continuous-CBS repository archive, its Examples/
#   DEST/ccbs/Instances/<set>/...     its Instances/<set>.zip, each unpacked; roadmaps.zip is
#                                     kept too (its super-dense roadmap stays in the zip)
#   DEST/ccbs/Instances/warehouse-10-20-10-2-2_random/map.repaired.xml
#                                     made here: the shipped map.xml with its corrupted names
#                                     (<roo1>, <wid1h>, <heigh1>, version "100") repaired and
#                                     its <grid> width and height put the right way round
# Every file must have the SHA-256 the manifest lists (paths relative to DEST), and only the
# manifest's files are written. Nothing is written to DEST unless all of them check out: the
# archives are unpacked into a temporary folder inside DEST, checked, then moved in place.
#
# Usage: bench/fetch-data.sh [--manifest FILE] [DEST]
#   DEST             default ../shared/data beside the repository, where bench/data-dir.sh
#                    looks for the full sets (elsewhere: run the scripts with MAPF_DATA=DEST)
#   --manifest FILE  default bench/data-manifest.sha256 (`sha256sum` format)
# Environment (for mirrors; file:// URLs work):
#   MAPF_MOVINGAI_URL  folder of mapf-map.zip and mapf-scen-random.zip
#                      (default https://movingai.com/benchmarks/mapf)
#   MAPF_CCBS_URL      the Continuous-CBS archive (default
#                      https://github.com/PathPlanning/Continuous-CBS/archive/refs/heads/master.zip)
# Exit status: 0 done, 1 a download failed or a file is missing or differs, 2 bad usage.
# Needs curl, python3 and coreutils.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)

usage() { echo "usage: bench/fetch-data.sh [--manifest FILE] [DEST]" >&2; exit 2; }
manifest=$ROOT/bench/data-manifest.sha256
dest=""
while [ $# -gt 0 ]; do
  case "$1" in
    --manifest) [ $# -ge 2 ] || usage; manifest=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0"; exit 0 ;;
    -*) echo "fetch-data: unknown option $1" >&2; usage ;;
    *) [ -z "$dest" ] || usage; dest=$1; shift ;;
  esac
done
dest=${dest:-$ROOT/../shared/data}
movingai_url=${MAPF_MOVINGAI_URL:-https://movingai.com/benchmarks/mapf}
ccbs_url=${MAPF_CCBS_URL:-https://github.com/PathPlanning/Continuous-CBS/archive/refs/heads/master.zip}

for tool in curl python3 sha256sum; do
  command -v "$tool" >/dev/null || { echo "fetch-data: needs $tool" >&2; exit 1; }
done
[ -f "$manifest" ] || { echo "fetch-data: $manifest: no such manifest" >&2; exit 2; }
manifest=$(cd "$(dirname "$manifest")" && pwd)/$(basename "$manifest")
bad=$(grep -nEv '^([0-9a-fA-F]{64} [ *][^/].*)?$' "$manifest" | head -n 1 || true)
[ -n "$bad" ] || bad=$(grep -nE '[ */]\.\.(/|$)' "$manifest" | head -n 1 || true)
if [ -n "$bad" ]; then
  echo "fetch-data: $manifest:${bad%%:*}: expected 'SHA256  PATH', PATH relative to DEST" >&2
  exit 2
fi

# The top folders the manifest fills (movingai, ccbs): none may exist in DEST yet.
tops=$(awk 'NF { sub(/^\*/, "", $2); split($2, p, "/"); print p[1] }' "$manifest" | sort -u)
[ -n "$tops" ] || { echo "fetch-data: $manifest lists no files" >&2; exit 2; }
created=""
[ -d "$dest" ] || created=yes
mkdir -p "$dest"
dest=$(cd "$dest" && pwd)
for top in $tops; do
  if [ -e "$dest/$top" ]; then
    echo "fetch-data: $dest/$top exists already; remove it first (nothing was written)" >&2
    exit 1
  fi
done

stage=$(mktemp -d "$dest/.fetch-data.XXXXXX")
# On failure, DEST is left as it was (a DEST made here is removed while still empty).
trap 'rm -rf "$stage"; [ -z "$created" ] || rmdir "$dest" 2>/dev/null || true' EXIT
mkdir -p "$stage/download" "$stage/out"

fetch() {  # URL FILE
  echo "fetch-data: downloading $1" >&2
  if ! curl -fsSL --retry 2 -o "$2" "$1"; then
    echo "fetch-data: $1: download failed (nothing was written to $dest)" >&2
    exit 1
  fi
}
archives=()
if grep -Eq '[ *]movingai/maps/' "$manifest"; then
  fetch "$movingai_url/mapf-map.zip" "$stage/download/mapf-map.zip"
  archives+=(movingai-maps="$stage/download/mapf-map.zip")
fi
if grep -Eq '[ *]movingai/scen-random/' "$manifest"; then
  fetch "$movingai_url/mapf-scen-random.zip" "$stage/download/mapf-scen-random.zip"
  archives+=(movingai-scen="$stage/download/mapf-scen-random.zip")
fi
if grep -Eq '[ *]ccbs/' "$manifest"; then
  fetch "$ccbs_url" "$stage/download/continuous-cbs.zip"
  archives+=(ccbs="$stage/download/continuous-cbs.zip")
fi

# Unpack the manifest's files into $stage/out and check them; on any missing or differing
# file, name each one and write nothing.
if ! python3 - "$manifest" "$stage/out" "${archives[@]}" <<'EOF'
import hashlib, io, os, posixpath, re, sys, zipfile

manifest, out, archives = sys.argv[1], sys.argv[2], sys.argv[3:]
wanted = {}
with open(manifest) as f:
    for n, line in enumerate(f, 1):
        if not line.strip():
            continue
        m = re.fullmatch(r"([0-9a-fA-F]{64}) [ *](.+)", line.rstrip("\n"))
        if not m or m.group(2).startswith("/") or ".." in m.group(2).split("/"):
            sys.exit(f"fetch-data: {manifest}:{n}: expected 'SHA256  PATH' (PATH relative)")
        wanted[m.group(2)] = m.group(1).lower()

found = {}  # path in DEST -> bytes

def keep(path, data):
    if path in wanted:
        found[path] = data

def strip_top(name):  # "top/a/b" -> "a/b"
    return name.split("/", 1)[1] if "/" in name else ""

def unpack_instances(set_name, data):
    # Instances/<set>.zip: files at its top level or in a folder named <set>/ (both occur
    # upstream); roadmaps.zip holds the folders sparse/, dense/, super-dense/.
    try:
        z = zipfile.ZipFile(io.BytesIO(data))
    except zipfile.BadZipFile:
        sys.exit(f"fetch-data: ccbs/Instances/{set_name}.zip: not a zip archive")
    with z:
        for m in z.infolist():
            if m.is_dir():
                continue
            rel = m.filename
            if rel.startswith(set_name + "/"):
                rel = rel[len(set_name) + 1:]
            target = f"ccbs/Instances/{set_name}/{rel}"
            if target in wanted:
                keep(target, z.read(m))

def repaired(xml):
    # The shipped warehouse map.xml has corrupted names (<roo1>, <wid1h>, <heigh1>, XML
    # version "100"), and its <grid> attributes swap width and height: they are set from the
    # <width> and <height> elements. Nothing else changes.
    for bad, good in ((b'version="100"', b'version="1.0"'), (b"roo1>", b"root>"),
                      (b"wid1h", b"width"), (b"heigh1", b"height")):
        xml = xml.replace(bad, good)
    w = re.search(rb"<width>(\d+)</width>", xml)
    h = re.search(rb"<height>(\d+)</height>", xml)
    if w and h:
        xml = re.sub(rb'<grid width="\d+" height="\d+">',
                     b'<grid width="' + w.group(1) + b'" height="' + h.group(1) + b'">', xml, 1)
    return xml

def open_zip(path):
    try:
        return zipfile.ZipFile(path)
    except zipfile.BadZipFile:
        sys.exit(f"fetch-data: {posixpath.basename(path)}: not a zip archive")

for spec in archives:
    kind, _, path = spec.partition("=")
    with open_zip(path) as z:
        for m in z.infolist():
            if m.is_dir():
                continue
            base = posixpath.basename(m.filename)
            if kind == "movingai-maps" and base.endswith(".map"):
                keep("movingai/maps/" + base, z.read(m))
            elif kind == "movingai-scen" and base.endswith(".scen"):
                keep("movingai/scen-random/" + base, z.read(m))
            elif kind == "ccbs":
                rel = strip_top(m.filename)  # GitHub archives have one top folder
                if rel.startswith("Examples/"):
                    keep("ccbs/" + rel, z.read(m))
                elif rel.startswith("Instances/") and rel.count("/") == 1 and rel.endswith(".zip"):
                    data = z.read(m)
                    keep("ccbs/" + rel, data)
                    unpack_instances(posixpath.basename(rel)[:-4], data)

warehouse = "ccbs/Instances/warehouse-10-20-10-2-2_random/"
if warehouse + "map.repaired.xml" in wanted and warehouse + "map.xml" in found:
    keep(warehouse + "map.repaired.xml", repaired(found[warehouse + "map.xml"]))

bad = 0
for path, digest in sorted(wanted.items()):
    if path not in found:
        print(f"fetch-data: {path}: missing from the downloaded archives", file=sys.stderr)
        bad += 1
        continue
    got = hashlib.sha256(found[path]).hexdigest()
    if got != digest:
        print(f"fetch-data: {path}: SHA-256 {got} differs from the manifest's {digest}",
              file=sys.stderr)
        bad += 1
if bad:
    sys.exit(f"fetch-data: {bad} of {len(wanted)} files missing or different")
for path, data in found.items():
    target = os.path.join(out, path)
    os.makedirs(os.path.dirname(target), exist_ok=True)
    with open(target, "wb") as f:
        f.write(data)
print(f"fetch-data: {len(found)} files checked against {manifest}", file=sys.stderr)
EOF
then
  echo "fetch-data: nothing was written to $dest" >&2
  exit 1
fi

# Same file system: each move is a rename.
for top in $tops; do mv "$stage/out/$top" "$dest/$top"; done
echo "fetch-data: the full sets are in $dest" >&2
if [ "$dest" != "$(cd "$ROOT/.." && pwd)/shared/data" ]; then
  echo "fetch-data: run the benchmark scripts with MAPF_DATA=$dest" >&2
fi
