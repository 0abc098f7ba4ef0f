#!/usr/bin/env bash
# Runs the examples of the user documents and compares what they print with what the documents
# say, so that the documents cannot drift from the tool.
#
# Usage: bench/check-docs.sh [--list] [--slow] [--show] [FILE.md ...] | --self-test
#   FILE.md   documents to check (default: README.md and docs/*.md)
#   --list    print the examples that would be run, run nothing
#   --slow    also run the examples marked `slow`
#   --show    print what each example printed (to write a document's expected output)
#   --self-test  run the checker on small documents whose outcome is known (a changed number
#             must fail, a changed time must not)
# Environment: MAPF, the mapf binary (default build/mapf).
#
# An example is a ```sh block preceded by a marker comment:
#
#   <!-- check -->                 run it; it must succeed (every command exits 0)
#   <!-- check exit=1 -->          run it; its last command must exit with status 1
#   <!-- check slow -->            run it only with --slow
#   <!-- no-check: why -->         never run it (e.g. it needs the full benchmark sets)
#
# When the block is followed (blank lines apart) by a ```text or ```json block, or by a
# Markdown table, that is its expected output (stdout and stderr together):
#   - text: every line must match, in order. Numbers must be equal, except times: a number
#     followed by " s", and the value of "runtime_s", match any number. A line "..." matches
#     any number of lines; "..." inside a line matches any text.
#   - table: the table's rows must equal the rows of the tables in the output (lines starting
#     with "|"), cell by cell; a column whose header ends in " s" (seconds) is not compared.
#     So solve times are checked only as "solved" / "timeout".
#
# The examples of one document run in order in one fresh temporary folder that links data/,
# tests/, bench/ and docs/ of this checkout and has build/mapf (and `mapf` on PATH) pointing
# to MAPF. They never see ../shared or MAPF_DATA. An example that names ../shared is an error.
#
# Prints one line per example (ok / FAIL / skip); exit status 0 when all ran as documented,
# 1 on any mismatch (naming the document and line), 2 on bad usage or a missing binary.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
MAPF=${MAPF:-$ROOT/build/mapf}
case "$MAPF" in /*) ;; *) MAPF=$(pwd)/$MAPF ;; esac
if [ ! -x "$MAPF" ]; then
  echo "check-docs: $MAPF: no mapf binary (build first, or set MAPF)" >&2
  exit 2
fi
exec /usr/bin/python3 "$ROOT/bench/check_docs.py" "$ROOT" "$MAPF" "$@"
