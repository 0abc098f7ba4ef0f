#!/usr/bin/env bash
# ctest "docs": the code docs/library.md shows is the code of examples/cpp/, which the install
# test builds and runs, so the document cannot drift from code that compiles and works.
#
# In the document, a line "<!-- code: PATH -->" or "<!-- code: PATH NAME -->" is followed by a
# fenced block that must equal the file PATH, or its region NAME: the lines between
# "// [NAME]" and "// [/NAME]". Every file of examples/cpp/ must be shown, whole or (when it
# has regions) region by region.
# Usage: check_doc_code.sh SOURCE_DIR
set -euo pipefail
src=$1
doc=docs/library.md
blocks=$(mktemp -d)
trap 'rm -rf "$blocks"' EXIT
failed=0

# region FILE [NAME]: the file, or the lines of its region NAME (fails when there is none).
region() {
  if [ -z "${2:-}" ]; then
    cat "$1"
    return
  fi
  awk -v start="// [$2]" -v stop="// [/$2]" '
    $0 == stop { inside = 0; stopped = 1 }
    inside { print }
    $0 == start { inside = 1; started = 1 }
    END { exit !(started && stopped) }' "$1"
}

# Splits the document: blocks/N.spec is "PATH [NAME]", blocks/N.block the block after it.
awk -v dir="$blocks" -v doc="$doc" '
  /^<!-- code: [^ ]+( [^ ]+)? -->$/ {
    n++
    print substr($0, 12, length($0) - 15) > (dir "/" n ".spec")
    close(dir "/" n ".spec")
    printf "" > (dir "/" n ".block")
    state = 1
    next
  }
  state == 1 {
    if ($0 !~ /^```/) { print doc ":" NR ": a code marker without a fenced block after it"; exit 1 }
    state = 2
    next
  }
  state == 2 && $0 == "```" { close(dir "/" n ".block"); state = 0; next }
  state == 2 { print > (dir "/" n ".block") }
  END { if (state != 0) { print doc ": unclosed code block"; exit 1 } }' "$src/$doc"

shown=""
for spec_file in "$blocks"/*.spec; do
  [ -e "$spec_file" ] || break
  read -r path name <"$spec_file" || true
  shown+="[$path ${name:-}]"
  if ! expected=$(region "$src/$path" "${name:-}"); then
    echo "$doc: shows $path ${name:-}, which does not exist"
    failed=1
    continue
  fi
  if ! diff -u <(printf '%s\n' "$expected") "${spec_file%.spec}.block" >"$blocks/diff"; then
    echo "$doc: the block of '$path ${name:-}' differs from the code (- code, + document):"
    cat "$blocks/diff"
    failed=1
  fi
done

for file in "$src"/examples/cpp/*; do
  path=${file#"$src/"}
  names=$(sed -n 's|^// \[\([a-z-]*\)\]$|\1|p' "$file")
  if [ -z "$names" ]; then
    [[ $shown == *"[$path ]"* ]] || { echo "$doc: does not show $path"; failed=1; }
  else
    for name in $names; do
      [[ $shown == *"[$path $name]"* ]] || { echo "$doc: does not show $path $name"; failed=1; }
    done
  fi
done

[ "$failed" -eq 0 ] && echo "check_doc_code: $doc shows the code of examples/cpp/"
exit "$failed"
