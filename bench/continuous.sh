#!/bin/sh
# Continuous CCBS benchmark on Continuous-CBS's instance families (its AAAI-21 protocol: 25
# tasks per agent count, 30 s each, agents of radius sqrt(2)/4; the first N agents of each
# task file).
#
# Usage: bench/continuous.sh [--tasks N | --task-range A-B] [--time SEC] [--family NAME]...
#                            [--agents A,B,...] [--param K=V]...
#   --tasks N      tasks per agent count (default 25, the protocol; fewer = a quick sample)
#   --task-range A-B  tasks A to B instead (e.g. 1-5 to develop on, 6-15 to report on)
#   --time SEC     time limit per run (default 30)
#   --family NAME  one of: empty-k3 den520d-k3 den520d-k4 den520d-k5 warehouse-k3 sparse
#                  dense super-dense (repeatable; default: all but super-dense)
#   --agents LIST  agent counts (default: a per-family list around its published limit)
#   --param K=V    a parameter of mapf's ccbs (repeatable), e.g. conflict_avoidance=off
# Environment:
#   MAPF_BIN   mapf binary (default build/mapf, built in Release if missing)
#   CCBS_BIN   a Continuous-CBS binary: when set, it runs side by side on the same tasks
#              (`CCBS map.xml task.xml config.xml`; its log goes to a temporary directory)
#   MAPF_DATA  the data folder (see bench/data-dir.sh); the instances are its ccbs/Instances
#   DATA       the instances folder itself, when set (instead of MAPF_DATA/ccbs/Instances)
#   SUPER_DENSE_DIR  where roadmaps.zip's super-dense folder is (default: unzipped into /tmp)
# Prints, per family and agent count: tasks solved by each solver, mean runtime over the
# tasks both solved, the runtime ratio (mapf / Continuous-CBS), and the sum-of-costs
# comparison where both solved (mean relative difference, counts lower/equal/higher).
set -e
cd "$(dirname "$0")/.."
ROOT=$(pwd)
MAPF_BIN=${MAPF_BIN:-$ROOT/build/mapf}
if [ -n "${DATA:-}" ]; then
  echo "bench: instances from $DATA (DATA)" >&2
else
  . bench/data-dir.sh
  DATA=$MAPF_DATA/ccbs/Instances
fi
if [ ! -x "$MAPF_BIN" ]; then
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --target mapf -j2 >/dev/null
fi
exec python3 - "$MAPF_BIN" "$DATA" "$@" <<'EOF'
import json, math, os, re, subprocess, sys, tempfile, time, zipfile

mapf_bin, data = sys.argv[1], sys.argv[2]
args = sys.argv[3:]
tasks, limit, families, agents_override = 25, 30.0, [], None
params = []
first_task = 1
i = 0
while i < len(args):
    a = args[i]
    if a == "--tasks": tasks = int(args[i + 1]); i += 2
    elif a == "--task-range":
        lo, _, hi = args[i + 1].partition("-")
        if not (lo.isdigit() and hi.isdigit() and 1 <= int(lo) <= int(hi)):
            sys.exit("bench/continuous.sh: --task-range needs A-B with 1 <= A <= B, got " + args[i + 1])
        first_task, tasks = int(lo), int(hi) - int(lo) + 1; i += 2
    elif a == "--time": limit = float(args[i + 1]); i += 2
    elif a == "--family": families.append(args[i + 1]); i += 2
    elif a == "--agents": agents_override = [int(x) for x in args[i + 1].split(",")]; i += 2
    elif a == "--param": params += ["--param", args[i + 1]]; i += 2
    else: sys.exit("unknown argument " + a)

RADIUS = "0.35355339059327373"  # sqrt(2)/4 in full: Continuous-CBS hard-codes it
# family: (directory, map file, neighbourhood 2^k or None for roadmaps, task name(n), agents)
FAMILIES = {
    "empty-k3": ("empty-16-16-random", "map.xml", 8, lambda n: f"empty-16-16-random-{n}.xml",
                 [15, 20, 23, 25]),
    "den520d-k3": ("den520d_random", "map.xml", 8, lambda n: f"den520d-random-{n}.xml",
                   [20, 25, 30, 33, 35]),
    "den520d-k4": ("den520d_random", "map.xml", 16, lambda n: f"den520d-random-{n}.xml",
                   [10, 15, 20, 25]),
    "den520d-k5": ("den520d_random", "map.xml", 32, lambda n: f"den520d-random-{n}.xml",
                   [10, 14, 18, 20]),
    "warehouse-k3": ("warehouse-10-20-10-2-2_random", "map.repaired.xml", 8,
                     lambda n: f"warehouse-10-20-10-2-2-random-{n}.xml", [30, 35, 41, 45]),
    "sparse": ("roadmaps/sparse", "map.xml", None, lambda n: f"{n}_task.xml", [10, 15, 20, 25]),
    "dense": ("roadmaps/dense", "map.xml", None, lambda n: f"{n}_task.xml", [10, 15, 21, 25]),
    "super-dense": ("roadmaps/super-dense", "map.xml", None, lambda n: f"{n}_task.xml",
                    [5, 10, 13]),
}
if not families:
    families = [f for f in FAMILIES if f != "super-dense"]
ccbs_bin = os.environ.get("CCBS_BIN")
work = tempfile.mkdtemp(prefix="mapf_continuous_bench_")

def family_dir(d):
    if d != "roadmaps/super-dense":
        return os.path.join(data, d)
    # roadmaps.zip holds super-dense/ at its top level.
    target = os.environ.get("SUPER_DENSE_DIR", "/tmp/mapf_ccbs_roadmaps")
    sd = os.path.join(target, "super-dense")
    if not os.path.isdir(sd):
        with zipfile.ZipFile(os.path.join(data, "roadmaps.zip")) as z:
            z.extractall(target, [m for m in z.namelist() if "super-dense" in m])
    return sd

def first_agents(task, n, out):
    # The first n <agent .../> lines of a task file (Continuous-CBS reads every agent).
    with open(task) as f:
        text = f.read()
    agents = re.findall(r"<agent\b[^>]*/>", text)
    with open(out, "w") as f:
        f.write('<?xml version="1.0" ?>\n<root>\n')
        for a in agents[:n]:
            f.write("   " + a + "\n")
        f.write("</root>\n")
    return len(agents) >= n

def spaced_map(mp):
    # Continuous-CBS reads grid rows only with spaces between cells ("0 1 0"); some shipped
    # maps (room, warehouse) write "010". Give it a copy with spaces (mapf reads both).
    text = open(mp).read()
    fixed = re.sub(r"<row>([01]+)</row>", lambda m: "<row>" + " ".join(m.group(1)) + "</row>", text)
    if fixed == text:
        return mp
    out = os.path.join(work, "spaced-" + os.path.basename(os.path.dirname(mp)) + ".xml")
    with open(out, "w") as f:
        f.write(fixed)
    return out

def write_config(path, k):
    conn = {4: 2, 8: 3, 16: 4, 32: 5}.get(k, 2)
    with open(path, "w") as f:
        f.write(f"""<?xml version="1.0" ?>
<root><algorithm>
  <use_cardinal>true</use_cardinal><use_disjoint_splitting>true</use_disjoint_splitting>
  <hlh_type>2</hlh_type><connectedness>{conn}</connectedness><focal_weight>1.0</focal_weight>
  <agent_size>{RADIUS}</agent_size><timelimit>{int(limit)}</timelimit>
  <precision>0.0000001</precision>
</algorithm></root>
""")

def run_mapf(mp, task, n, k):
    cmd = [mapf_bin, "solve", "--solver", "ccbs", "--ccbs-map", mp, "--ccbs-task", task,
           "--agents", str(n), "--radius", RADIUS, "--time-limit", str(limit), "--stats-json"] + params
    if k:
        cmd += ["--neighborhood", str(k)]
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=limit * 3 + 30)
    wall = time.time() - t0
    try:
        js = json.loads(p.stdout.strip().splitlines()[-1])
    except Exception:
        return {"solved": False, "time": wall, "soc": None, "err": p.stderr.strip()[-200:]}
    return {"solved": bool(js.get("solved")), "time": js.get("runtime_s", wall),
            "soc": js.get("soc")}

def run_upstream(mp, task, cfg):
    t0 = time.time()
    try:
        p = subprocess.run([ccbs_bin, mp, task, cfg], capture_output=True, text=True,
                           timeout=limit * 3 + 30)
        out = p.stdout
    except subprocess.TimeoutExpired:
        out = ""
    wall = time.time() - t0
    found = re.search(r"found:\s*true", out) is not None
    rt = re.search(r"Runtime:\s*([0-9.eE+-]+)", out)
    ft = re.search(r"Flowtime:\s*([0-9.eE+-]+)", out)
    # Upstream's runtime counts the search only; it gives up at its own time limit.
    t = float(rt.group(1)) if rt else wall
    soc = float(ft.group(1)) if ft else None
    # Its log (TASK_log.xml) has the flowtime in full precision (stdout has 6 digits).
    log = task[:-4] + "_log.xml"
    if found and os.path.exists(log):
        m = re.search(r'<summary[^>]*flowtime="([0-9.eE+-]+)"', open(log).read())
        if m:
            soc = float(m.group(1))
        os.remove(log)
    return {"solved": found and t <= limit, "time": t, "soc": soc}

def mean(xs):
    return sum(xs) / len(xs) if xs else float("nan")

print(f"# time limit {limit:g} s, tasks {first_task} to {first_task + tasks - 1} per agent count, radius {RADIUS}"
      + (f", Continuous-CBS: {ccbs_bin}" if ccbs_bin else ""))
header = "family        agents  mapf_solved  mapf_mean_s"
if ccbs_bin:
    header += "  ccbs_solved  ccbs_mean_s  both  ratio_mean  soc_rel_diff  soc_lower/equal/higher"
print(header)
for fam in families:
    d, mapname, k, taskname, counts = FAMILIES[fam]
    fdir = family_dir(d)
    mp = os.path.join(fdir, mapname)
    upstream_map = spaced_map(mp) if ccbs_bin else mp
    cfg = os.path.join(work, f"config-{fam}.xml")
    write_config(cfg, k)
    for n in agents_override or counts:
        rows = []
        for t in range(first_task, first_task + tasks):
            src = os.path.join(fdir, taskname(t))
            if not os.path.exists(src):
                continue
            task = os.path.join(work, f"{fam}-{n}-{t}.xml")
            if not first_agents(src, n, task):
                continue
            m = run_mapf(mp, src, n, k)
            u = run_upstream(upstream_map, task, cfg) if ccbs_bin else None
            rows.append((m, u))
        ms = sum(1 for m, _ in rows if m["solved"])
        line = f"{fam:<13} {n:>6}  {ms:>5}/{len(rows):<5}  {mean([m['time'] for m, _ in rows if m['solved']]):>11.3f}"
        if ccbs_bin:
            us = sum(1 for _, u in rows if u["solved"])
            both = [(m, u) for m, u in rows if m["solved"] and u["solved"]]
            ratios = [max(m["time"], 1e-3) / max(u["time"], 1e-3) for m, u in both]
            rel = [(m["soc"] - u["soc"]) / u["soc"] for m, u in both if m["soc"] and u["soc"]]
            lower = sum(1 for r in rel if r < -1e-6)
            higher = sum(1 for r in rel if r > 1e-6)
            line += (f"  {us:>5}/{len(rows):<5}  {mean([u['time'] for _, u in rows if u['solved']]):>11.3f}"
                     f"  {len(both):>4}  {mean(ratios):>10.3f}  {mean(rel):>+12.2e}"
                     f"  {lower}/{len(rel) - lower - higher}/{higher}")
        print(line, flush=True)
EOF
