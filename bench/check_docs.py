"""The examples of the user documents against the tool: see bench/check-docs.sh for the rules.

Usage (through bench/check-docs.sh): check_docs.py ROOT MAPF [--list] [--slow] [--show] [FILE.md ...]
                                      check_docs.py ROOT MAPF --self-test
"""
import functools
import glob
import os
import re
import shutil
import subprocess
import sys
import tempfile

SHELL_FENCES = {"sh", "bash", "shell"}
OUTPUT_FENCES = {"text", "json"}
MARKER = re.compile(r"^<!--\s*(check|no-check)\b(.*?)-->\s*$")
TIMEOUT_S = {"normal": 300, "slow": 4 * 3600}

# A time in the output: a number followed by " s", the value of "runtime_s", a plan's comp_time=.
NUMBER = r"[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?"
TIME = re.compile(r"(?<![\w.])" + NUMBER + r"(?= s(?!\w))|(?<=\"runtime_s\": )" + NUMBER
                  + r"|(?<=^comp_time=)" + NUMBER)


class Example:
    def __init__(self, doc, line, marker, options, script):
        self.doc, self.line, self.marker, self.options, self.script = (
            doc, line, marker, options, script)
        self.expected = None        # ("text" | "table", [(line number, text), ...])
        self.problem = None         # a mistake in the document itself

    def where(self, line=None):
        return "%s:%d" % (self.doc, line or self.line)

    def summary(self):
        commands = shell_commands(self.script)
        first = commands[0] if commands else ""
        if len(first) > 70:
            first = first[:67] + "..."
        more = " (+%d more)" % (len(commands) - 1) if len(commands) > 1 else ""
        return first + more


def shell_commands(script):
    """The command lines of a script: comments, continuation lines and here-documents aside."""
    commands, continued, heredoc = [], False, None
    for line in script.splitlines():
        if heredoc is not None:
            heredoc = None if line.strip() == heredoc else heredoc
            continue
        if not continued and line.strip() and not line.lstrip().startswith("#"):
            commands.append(line.strip())
        continued = line.rstrip().endswith("\\")
        m = re.search(r"<<-?\s*['\"]?(\w+)", line)
        if m:
            heredoc = m.group(1)
    return commands


def fence(line):
    """(indent, info) when LINE opens or closes a fenced block, else None."""
    stripped = line.lstrip()
    if not stripped.startswith("```"):
        return None
    return len(line) - len(stripped), stripped[3:].strip()


def read_block(lines, start):
    """Lines of the fenced block opening at START (0-based); returns (content, index after)."""
    indent, _ = fence(lines[start])
    content = []
    i = start + 1
    while i < len(lines) and fence(lines[i]) is None:
        content.append((i + 1, lines[i][indent:] if lines[i][:indent].strip() == "" else lines[i]))
        i += 1
    return content, i + 1


def next_nonblank(lines, i):
    while i < len(lines) and not lines[i].strip():
        i += 1
    return i


def parse(doc, text):
    """The ```sh blocks of a document, with their markers and expected outputs."""
    lines = text.split("\n")
    examples = []
    pending = None                  # (line number, kind, options) of the last marker
    i = 0
    while i < len(lines):
        line = lines[i]
        m = MARKER.match(line.strip())
        if m:
            if pending:
                examples.append(orphan(doc, pending))
            pending = (i + 1, m.group(1), m.group(2).strip().lstrip(":").strip())
            i += 1
            continue
        f = fence(line)
        if f is None:
            if line.strip() and pending:
                examples.append(orphan(doc, pending))
                pending = None
            i += 1
            continue
        content, after = read_block(lines, i)
        if f[1] not in SHELL_FENCES:
            if pending:
                examples.append(orphan(doc, pending))
                pending = None
            i = after
            continue
        marker, options = (pending[1], pending[2]) if pending else (None, "")
        pending = None
        example = Example(doc, i + 1, marker, options, "\n".join(t for _, t in content) + "\n")
        examples.append(example)
        i = after
        if marker != "check":
            continue
        j = next_nonblank(lines, i)
        if j < len(lines) and fence(lines[j]) and fence(lines[j])[1] in OUTPUT_FENCES:
            output, i = read_block(lines, j)
            example.expected = ("text", output)
        elif j < len(lines) and lines[j].lstrip().startswith("|"):
            table = []
            while j < len(lines) and lines[j].lstrip().startswith("|"):
                table.append((j + 1, lines[j].strip()))
                j += 1
            example.expected = ("table", table)
            i = j
    if pending:
        examples.append(orphan(doc, pending))
    return examples


def orphan(doc, pending):
    example = Example(doc, pending[0], "check", "", "")
    example.problem = "%s:%d: a marker that is not right before a ```sh block" % (doc, pending[0])
    return example


def parse_options(example):
    """{"exit": N, "slow": bool} from the marker's words; sets example.problem when unknown."""
    options = {"exit": 0, "slow": False}
    if example.marker != "check":
        return options
    for word in example.options.split():
        if word == "slow":
            options["slow"] = True
        elif re.fullmatch(r"exit=\d+", word):
            options["exit"] = int(word[5:])
        else:
            example.problem = "%s: unknown marker option '%s' (expected exit=N or slow)" % (
                example.where(), word)
    return options


# ---- comparing outputs ---------------------------------------------------------------------

def line_pattern(text):
    """The regex one expected line stands for: '...' is any text, times are any number."""
    parts = []
    for piece in text.split("..."):
        out, pos = [], 0
        for m in TIME.finditer(piece):
            out.append(re.escape(piece[pos:m.start()]))
            out.append(NUMBER)
            pos = m.end()
        out.append(re.escape(piece[pos:]))
        parts.append("".join(out))
    return re.compile(".*".join(parts) + r"\Z")


def trim(lines):
    """Lines without trailing blanks, without blank lines at the start and the end."""
    lines = [(n, t.rstrip()) for n, t in lines]
    while lines and not lines[0][1]:
        lines.pop(0)
    while lines and not lines[-1][1]:
        lines.pop()
    return lines


def compare_text(example, expected, actual):
    """None when ACTUAL (list of str) matches the expected lines, else a message."""
    expected = trim(expected)
    actual = [t for _, t in trim(list(enumerate(actual)))]
    patterns = [None if t.strip() == "..." else line_pattern(t) for _, t in expected]
    furthest = [-1, 0]              # the expected line reached last, and the output line there

    @functools.lru_cache(maxsize=None)
    def match(i, j):
        if i == len(expected):
            if j == len(actual):
                return True
            note(i, j)
            return False
        if patterns[i] is None:
            return any(match(i + 1, k) for k in range(j, len(actual) + 1))
        if j < len(actual) and patterns[i].match(actual[j]):
            return match(i + 1, j + 1)
        note(i, j)
        return False

    def note(i, j):
        if i > furthest[0]:
            furthest[0], furthest[1] = i, j

    sys.setrecursionlimit(max(1000, 4 * (len(expected) + len(actual)) + 100))
    if match(0, 0):
        return None
    i, j = furthest
    got = repr(actual[j]) if j < len(actual) else "the end of the output"
    if i == len(expected):
        return "%s: the output goes on after the document's last line: %s" % (
            example.where(expected[-1][0] if expected else None), got)
    return "%s: the document says %r, the tool prints %s" % (
        example.where(expected[i][0]), expected[i][1], got)


def cells(row):
    return [c.strip() for c in row.strip().strip("|").split("|")]


def is_separator(row_cells):
    return all(re.fullmatch(r":?-+:?", c) for c in row_cells)


def compare_table(example, expected, actual):
    """None when the table rows of ACTUAL equal the expected table, times aside."""
    rows = [l.strip() for l in actual if l.lstrip().startswith("|")]
    if len(rows) != len(expected):
        return "%s: the document's table has %d rows, the tool printed %d" % (
            example.where(expected[0][0]), len(expected), len(rows))
    times = set()
    for (line, want), got in zip(expected, rows):
        want_cells, got_cells = cells(want), cells(got)
        if is_separator(want_cells) and is_separator(got_cells):
            continue
        if len(want_cells) != len(got_cells):
            return "%s: %d cells in the document, %d printed: %r" % (
                example.where(line), len(want_cells), len(got_cells), got)
        if not times and line == expected[0][0]:
            times = {k for k, c in enumerate(want_cells) if c == "s" or c.endswith(" s")}
        for k, (w, g) in enumerate(zip(want_cells, got_cells)):
            if k not in times and w != g:
                return "%s: the document says %r, the tool prints %r (row %r)" % (
                    example.where(line), w, g, got)
    return None


# ---- running -------------------------------------------------------------------------------

def sandbox(root, mapf):
    """A fresh folder that looks like a checkout with build/mapf = MAPF, and its environment."""
    tmp = tempfile.mkdtemp(prefix="mapf-docs-")
    for name in ("data", "tests", "bench", "docs"):
        os.symlink(os.path.join(root, name), os.path.join(tmp, name))
    os.mkdir(os.path.join(tmp, "build"))
    os.symlink(mapf, os.path.join(tmp, "build", "mapf"))
    env = dict(os.environ)
    env.pop("MAPF_DATA", None)
    env.update({
        "PATH": os.path.join(tmp, "build") + os.pathsep + env.get("PATH", ""),
        "MAPF_BIN": mapf,
        "MAPF_CACHE_DIR": os.path.join(tmp, ".cache"),
        "LC_ALL": "C",
    })
    return tmp, env


def run(example, options, tmp, env, show):
    """None when the example ran as its document says, else a message."""
    if re.search(r"\.\./shared|MAPF_DATA", example.script):
        return "%s: a checked example must not read ../shared or MAPF_DATA" % example.where()
    shell = ["bash", "-c", example.script] if options["exit"] else [
        "bash", "-e", "-o", "pipefail", "-c", example.script]
    limit = TIMEOUT_S["slow" if options["slow"] else "normal"]
    try:
        done = subprocess.run(shell, cwd=tmp, env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, timeout=limit)
    except subprocess.TimeoutExpired:
        return "%s: still running after %d s" % (example.where(), limit)
    output = done.stdout.decode("utf-8", "replace").split("\n")
    if show:
        print("      %s printed (exit status %d):" % (example.where(), done.returncode))
        for l in trim(list(enumerate(output))):
            print("        " + l[1])
    if done.returncode != options["exit"]:
        tail = "; ".join(l for l in output if l.strip())[-300:]
        return "%s: exit status %d, the document expects %d (output: %s)" % (
            example.where(), done.returncode, options["exit"], tail)
    if example.expected is None:
        return None
    kind, lines = example.expected
    if kind == "table":
        return compare_table(example, lines, output)
    return compare_text(example, lines, output)


# ---- the checker checked ------------------------------------------------------------------

SELF_TEST = [
    # (what, document, the example must pass)
    ("a right output passes", """<!-- check -->
```sh
build/mapf solve --instance data/example.json
```

```text
cbs: solved 20 agents on random-32-32-10.map: soc 474, makespan 53, fuel 473, 9.999 s, 7 nodes expanded
```
""", True),
    ("a changed sum of costs fails", """<!-- check -->
```sh
build/mapf solve --instance data/example.json
```

```text
cbs: solved 20 agents on random-32-32-10.map: soc 475, makespan 53, fuel 473, 0.001 s, 7 nodes expanded
```
""", False),
    ("a changed node count fails", """<!-- check -->
```sh
build/mapf solve --instance data/example.json
```

```text
cbs: solved 20 agents on random-32-32-10.map: soc 474, makespan 53, fuel 473, 0.001 s, 8 nodes expanded
```
""", False),
    ("'...' stands for lines and text", """<!-- check -->
```sh
build/mapf solve --instance data/example.json --stats-json
build/mapf solve --instance data/example.json --plan p.json
```

```text
{"solved": true, "status": "solved", ..., "soc": 474, ...}
...
```
""", True),
    ("a missing line fails", """<!-- check -->
```sh
build/mapf solve --instance data/example.json --plan p.json
```

```text
cbs: solved 20 agents on random-32-32-10.map: soc 474, makespan 53, fuel 473, 0.001 s, 7 nodes expanded
```
""", False),
    ("a table with a changed count fails, times aside", """<!-- check -->
```sh
build/mapf bench --map data/maps/random-32-32-10.map --scen data/scen/random-32-32-10-random-1.scen \\
    --solver cbs --time-limit 5 --max-agents 5 --out quick.csv
```

| map | size | problems | solved | min | max |
|:----|:-----|---------:|-------:|----:|----:|
| random-32-32-10 | 32x32 | 1 | 4 | 5 | 4 |
""", False),
    ("a table's time column is not compared", """<!-- check -->
```sh
printf '| case | solve s | status |\\n|---|---:|---|\\n| a | 0.5 | solved |\\n'
```

| case | solve s | status |
|---|---:|---|
| a | 29.9 | solved |
""", True),
    ("solved against timeout fails", """<!-- check -->
```sh
printf '| case | solve s | status |\\n|---|---:|---|\\n| a | 0.5 | solved |\\n'
```

| case | solve s | status |
|---|---:|---|
| a | 30.0 | timeout |
""", False),
    ("an unexpected exit status fails", """<!-- check -->
```sh
build/mapf solve --instance data/example.json --objective fuel
```
""", False),
    ("the documented exit status passes", """<!-- check exit=1 -->
```sh
build/mapf solve --instance data/example.json --objective fuel
```
""", True),
    ("a marker before no ```sh block fails", """<!-- check -->
Some text.
""", False),
]


def self_test(root, mapf):
    """Runs the checker on small documents with known outcomes; 0 when each comes out right."""
    wrong = 0
    for what, text, passes in SELF_TEST:
        tmp, env = sandbox(root, mapf)
        try:
            problems = []
            for example in parse("self-test.md", text):
                options = parse_options(example)
                problem = example.problem or run(example, options, tmp, env, False)
                if problem:
                    problems.append(problem)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        right = (not problems) == passes
        wrong += not right
        print("%s  %s%s" % ("ok  " if right else "FAIL", what,
                            "" if passes else " (%s)" % "; ".join(problems)))
    print("check-docs self-test: %d cases, %d wrong" % (len(SELF_TEST), wrong))
    return 1 if wrong else 0


def main(argv):
    root, mapf, args = argv[1], argv[2], argv[3:]
    if args == ["--self-test"]:
        return self_test(root, mapf)
    listing = "--list" in args
    slow = "--slow" in args
    show = "--show" in args
    docs = [a for a in args if a not in ("--list", "--slow", "--show")]
    for a in docs:
        if a.startswith("-"):
            print("check-docs: unknown option %s" % a, file=sys.stderr)
            return 2
    if not docs:
        docs = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    failures = checked = 0
    for path in docs:
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            print("check-docs: %s: %s" % (path, e.strerror), file=sys.stderr)
            return 2
        doc = os.path.relpath(os.path.abspath(path), root)
        tmp, env = None, None
        try:
            for example in parse(doc, text):
                options = parse_options(example)
                if example.problem:
                    print("FAIL  " + example.problem)
                    failures += 1
                    continue
                if example.marker is None:
                    print("skip  %s  not marked: %s" % (example.where(), example.summary()))
                    continue
                if example.marker == "no-check":
                    print("skip  %s  no-check: %s" % (example.where(), example.options))
                    continue
                if options["slow"] and not slow:
                    print("skip  %s  slow (--slow runs it): %s" % (example.where(), example.summary()))
                    continue
                if listing:
                    print("run   %s%s" % (example.where(), "  (exit %d)" % options["exit"]
                                          if options["exit"] else ""))
                    for l in example.script.rstrip("\n").split("\n"):
                        print("        " + l)
                    continue
                if tmp is None:
                    tmp, env = sandbox(root, mapf)
                checked += 1
                problem = run(example, options, tmp, env, show)
                if problem:
                    print("FAIL  " + problem)
                    failures += 1
                else:
                    print("ok    %s  %s" % (example.where(), example.summary()))
        finally:
            if tmp:
                shutil.rmtree(tmp, ignore_errors=True)
    if not listing:
        print("check-docs: %d examples run, %d failed" % (checked, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
