#!/bin/sh
# Fleets in continuous space: mapf's sipp-pp (prioritized planning with continuous SIPP), or
# any mapf solver, on den520d with 8 neighbours and discs of radius sqrt(2)/4 (the first N
# agents of each MovingAI random scenario), on a Continuous-CBS roadmap instance, or on a
# scene with its own agents; optionally side by side with two public solvers that the user
# builds from their own sources (they are not part of mapf):
#   AA-SIPP(m)      https://github.com/PathPlanning/AA-SIPP-m      (prioritized AA-SIPP, grids)
#   Continuous-CBS  https://github.com/PathPlanning/Continuous-CBS (CCBS, grids and roadmaps)
# Each builds with `cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build`
# (Continuous-CBS needs the Boost headers: Debian libboost-dev); point AASIPP_BIN and CCBS_BIN
# at the binaries (build/AA-SIPP-m, build/CCBS). Unset, only mapf runs.
#
# Usage: bench/fleet.sh [--agents A,B,...] [--scens 1,2,...] [--time SEC] [--neighborhood K]
#                       [--map NAME | --ccbs-instance DIR | --scene FILE --roadmap G]
#                       [--solver NAME] [--param KEY=VALUE]... [--focal W] [--repeat R]
#                       [--keep-going] [--check] [--peer-order same|own] [--curve]
#   --agents LIST   agent counts (default 100,200,500,1000)
#   --scens LIST    scenario numbers of MAP-random-N.scen, or task numbers N of
#                   DIR/N_task.xml (default 1)
#   --time SEC      time limit per run (default 60), for mapf and for each peer
#   --neighborhood K  grid moves (default 8; the peers' connectedness log2(K))
#   --map NAME      a MovingAI map of MAPF_DATA/movingai/maps (default den520d)
#   --ccbs-instance DIR  a Continuous-CBS roadmap instance folder instead (map.xml, N_task.xml,
#                   e.g. MAPF_DATA/ccbs/Instances/roadmaps/sparse); AA-SIPP(m) does not run
#                   (it plans on grids only)
#   --scene FILE --roadmap G  a mapf scene with its own agents (shapes) and a roadmap built by
#                   `mapf roadmap build`: mapf only, the first N agents of the scene
#   --solver NAME   the mapf solver (default sipp-pp); with the anytime sipp-lns each mapf
#                   row notes its first plan's soc / lower bound and its iterations
#   --param K=V     a mapf solver parameter (repeatable), e.g. --param order=longest-first,
#                   or --param w=1.1 for a bounded-suboptimal ccbs (a solver with a proven
#                   lower bound, ccbs: its rows note it, stats-json lower_bound, and soc / it)
#   --focal W       Continuous-CBS's focal_weight (default 1: optimal CCBS)
#   --repeat R      run each task R times, mapf and the peers in turn (A B A B ..., the order
#                   reversed every other round); rows per run and the medians (default 1)
#   --peer-order same|own  AA-SIPP(m)'s priorities: mapf's shortest-first order (same, the
#                   default) or its own shortest_first (straight-line distances)
#   --check         write the peers' plans (AA-SIPP(m)'s log level 1, timed with it) and check
#                   each solved one with `mapf validate` (the note after the row)
#   --curve         (sipp-lns) after each mapf row, the sum of costs as it fell (mapf solve
#                   --progress): seconds, soc, soc / lower bound
#   --keep-going    run larger agent counts after a solver failed a smaller one (by default
#                   a solver that fails N agents of a scenario is not run on more)
# Environment:
#   MAPF_BIN    mapf binary (default build/mapf, built in Release if missing)
#   MAPF_DATA   the data folder (see bench/data-dir.sh): movingai/maps, movingai/scen-random,
#               ccbs/Instances
#   AASIPP_BIN  the AA-SIPP(m) binary (unset: not run)
#   CCBS_BIN    the Continuous-CBS binary (unset: not run)
# Every run is timed by /usr/bin/time -v: CPU seconds (user + system) and peak memory (maximum
# resident set size) of the whole process (for mapf: reading the input, the solver and the
# validator that checks the plan; for the peers: reading their XML and planning; AA-SIPP(m)
# writes no log unless --check, Continuous-CBS always writes its log). A peer past the time limit (AA-SIPP(m) checks its limit only between priority
# orders) is killed 5 s after it (status timeout). Rows: status, the solver's own seconds
# (solve_s: mapf's runtime_s, the peers' printed Runtime), wall and CPU seconds, peak
# memory, sum of costs, the lower bound (grids: the sum of the agents' single-agent shortest
# times, the scenario's optimal lengths, octile distances without corner cutting, which is
# what a disc of radius sqrt(2)/4 may do with 8 neighbours, at speed 1) and their ratio; with
# one peer, the ratios mapf / peer of CPU time and of sum of costs, pair by pair where both
# solved (with --repeat, their medians).
#
# The same problem for all three: each agent a disc of radius sqrt(2)/4 (mapf --radius, the
# peers' size / agent_size, both a radius), speed 1, moves between cell centres (2^k
# neighbours) or along roadmap edges, waits of any duration, agents stay at their targets,
# two discs collide when closer than the sum of their radii (touching is allowed in all
# three). Corner cutting: none in all three (mapf forbids a move whose segment meets a blocked
# cell; the peers check the cells the disc sweeps, which for this radius are the same cells).
# Model differences that remain: AA-SIPP(m)'s own shortest_first sorts by straight-line
# distance, mapf's by shortest time around the obstacles, so by default the script hands it the
# agents already in mapf's order (fifo); on failure it re-orders at random (mapf's restarts are
# random orders with the failed agents first); AA-SIPP(m) plans on grids only and checks its
# time limit only between orders; the peers do not validate their plans (--check does).
# Continuous-CBS's collision test has tolerances (it bisects to its precision, 1e-7 here, and
# compares with 1e-8), mapf's validator has none: --check may report overlaps of 1e-7 in
# Continuous-CBS's plans. Continuous-CBS's agents are the scenario's first N in the scenario's order (CCBS is optimal:
# the order does not matter).
set -e
cd "$(dirname "$0")/.."
ROOT=$(pwd)
MAPF_BIN=${MAPF_BIN:-$ROOT/build/mapf}
. bench/data-dir.sh
if [ ! -x "$MAPF_BIN" ]; then
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --target mapf -j2 >/dev/null
fi
for peer in "${AASIPP_BIN:-}" "${CCBS_BIN:-}"; do
  if [ -n "$peer" ] && [ ! -x "$peer" ]; then
    echo "bench/fleet.sh: $peer: not an executable (AASIPP_BIN / CCBS_BIN)" >&2
    exit 2
  fi
done
[ -x /usr/bin/time ] || { echo "bench/fleet.sh: needs /usr/bin/time (Debian package time)" >&2; exit 2; }
exec python3 - "$MAPF_BIN" "$MAPF_DATA" "${AASIPP_BIN:-}" "${CCBS_BIN:-}" "$@" <<'EOF'
import collections, json, math, os, re, shutil, statistics, subprocess, sys, tempfile, time

mapf_bin, data, aasipp_bin, ccbs_bin = sys.argv[1:5]
args = sys.argv[5:]
agents, scens, limit, k, mapname = [100, 200, 500, 1000], [1], 60.0, 8, "den520d"
solver, params, focal, repeat, keep_going, check, peer_order = "sipp-pp", [], "1", 1, False, False, "same"
curve = False
instance = scene = roadmap = None
i = 0
while i < len(args):
    a = args[i]
    if a in ("--agents", "--scens", "--time", "--neighborhood", "--map", "--param", "--solver",
             "--focal", "--repeat", "--ccbs-instance", "--scene", "--roadmap", "--peer-order") and i + 1 >= len(args):
        sys.exit(f"bench/fleet.sh: {a} needs a value")
    if a == "--agents": agents = [int(x) for x in args[i + 1].split(",")]; i += 2
    elif a == "--scens": scens = [int(x) for x in args[i + 1].split(",")]; i += 2
    elif a == "--time": limit = float(args[i + 1]); i += 2
    elif a == "--neighborhood": k = int(args[i + 1]); i += 2
    elif a == "--map": mapname = args[i + 1]; i += 2
    elif a == "--param": params.append(args[i + 1]); i += 2
    elif a == "--solver": solver = args[i + 1]; i += 2
    elif a == "--focal": focal = args[i + 1]; i += 2
    elif a == "--repeat": repeat = int(args[i + 1]); i += 2
    elif a == "--ccbs-instance": instance = args[i + 1]; i += 2
    elif a == "--scene": scene = args[i + 1]; i += 2
    elif a == "--roadmap": roadmap = args[i + 1]; i += 2
    elif a == "--keep-going": keep_going = True; i += 1
    elif a == "--check": check = True; i += 1
    elif a == "--curve": curve = True; i += 1
    elif a == "--peer-order": peer_order = args[i + 1]; i += 2
    else: sys.exit("bench/fleet.sh: unknown argument " + a)
if (scene is None) != (roadmap is None):
    sys.exit("bench/fleet.sh: --scene and --roadmap go together")
if k not in (4, 8, 16, 32):
    sys.exit("bench/fleet.sh: --neighborhood must be 4, 8, 16 or 32")
if peer_order not in ("same", "own"):
    sys.exit("bench/fleet.sh: --peer-order must be same or own")
if float(focal) < 1:
    sys.exit("bench/fleet.sh: --focal must be at least 1")

RADIUS = "0.35355339059327373"  # sqrt(2)/4
CONNECTEDNESS = {4: 2, 8: 3, 16: 4, 32: 5}[k]  # the peers' name for 2^k neighbours
work = tempfile.mkdtemp(prefix="mapf-fleet-")
mode = "scene" if scene else ("roadmap" if instance else "grid")

def timed(cmd, cwd=None):
    """Runs cmd under /usr/bin/time -v: (stdout, stderr, cpu s, wall s, peak MB, exit code)."""
    tfile = os.path.join(work, "time.txt")
    full = ["/usr/bin/time", "-v", "-o", tfile, "timeout", "-s", "KILL", str(limit + 5)] + cmd
    t0 = time.time()
    proc = subprocess.run(full, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
    wall = time.time() - t0
    text = open(tfile).read()
    def field(name):
        m = re.search(re.escape(name) + r":\s*([0-9.]+)", text)
        return float(m.group(1)) if m else 0.0
    cpu = field("User time (seconds)") + field("System time (seconds)")
    mem = field("Maximum resident set size (kbytes)") / 1024
    m = re.search(r"Exit status:\s*(-?\d+)", text)
    code = int(m.group(1)) if m else proc.returncode
    return proc.stdout, proc.stderr, cpu, wall, mem, code

# ---- the tasks: (sources, targets) as grid cells (row, column) or roadmap vertex ids ----

def read_movingai_map(path):
    with open(path) as f:
        lines = f.read().split("\n")
    h = int(lines[1].split()[1]); w = int(lines[2].split()[1])
    rows = lines[4:4 + h]
    return h, w, [["0" if c in ".GS" else "1" for c in r[:w]] for r in rows]

def read_scen(path):
    rows = []
    with open(path) as f:
        for line in f:
            p = line.split()
            if len(p) >= 9 and p[0] != "version":
                # x = column, y = row
                rows.append(((int(p[5]), int(p[4])), (int(p[7]), int(p[6])), float(p[8])))
    return rows

def read_ccbs_tasks(path):
    rows = []
    with open(path) as f:
        for m in re.finditer(r"<agent\b[^>]*>", f.read()):
            attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(0)))
            rows.append((int(attrs["start_id"]), int(attrs["goal_id"]), None))
    return rows

def write(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path

# ---- each solver: a command for a task, and how its output reads ----

def mapf_command(scen_path, n, task_xml):
    # task_xml: the first n agents' task file (roadmaps)
    if mode == "grid":
        cmd = [mapf_bin, "solve", "-m", mp, "-a", scen_path, "-k", str(n),
               "--neighborhood", str(k), "--radius", RADIUS]
    elif mode == "roadmap":
        cmd = [mapf_bin, "solve", "--ccbs-map", os.path.join(instance, "map.xml"),
               "--ccbs-task", task_xml, "--radius", RADIUS]
    else:
        cmd = [mapf_bin, "solve", "--scene", scene, "--roadmap", roadmap, "-k", str(n)]
    cmd += ["--solver", solver, "--time-limit", str(limit), "--stats-json"]
    if curve:
        cmd.append("--progress")
    for p in params:
        cmd += ["--param", p]
    return cmd

def mapf_result(out, err, code):
    try:
        js = json.loads(out.strip().splitlines()[-1])
    except Exception:
        return "error", None, None, (err.strip() or out.strip())[-160:]
    status = js.get("status", "?")
    soc = js.get("soc") if status == "solved" else None
    if soc is not None and not js.get("validated"):
        status = "invalid"
    note = js.get("message", "")[:160] if status == "error" else ""
    if js.get("initial_soc") is not None and soc is not None:  # anytime (sipp-lns, ccbs's incumbent)
        note = f"first plan soc {js['initial_soc']:.2f} at {js.get('initial_runtime_s', 0):.2f} s, " \
               f"{js.get('iterations', 0)} iterations"
    if js.get("lower_bound") and soc is not None:  # a solver's proven bound (ccbs, any w)
        note += (", " if note else "") + \
            f"solver lower bound {js['lower_bound']:.2f}, soc / it {soc / js['lower_bound']:.4f}"
    return status, soc, js.get("runtime_s"), note

def aasipp_files(n, tasks):
    # Map: rows of 0 (free) and 1 (blocked); agents: start.x = column, start.y = row, id = the
    # agent's index in the scenario. With --peer-order same (the default) the agents are
    # written in mapf's shortest-first order (the scenario's optimal lengths, which are the
    # single-agent shortest times of these discs, ties by index) and planned first in, first
    # out; with --peer-order own AA-SIPP(m) orders them shortest_first itself (by the
    # straight-line distance from start to goal).
    agents_in_order = list(enumerate(tasks[:n]))
    if peer_order == "same":
        agents_in_order.sort(key=lambda a: (a[1][2], a[0]))
    agent_rows = "\n".join(
        f'    <agent id="{i}" start.x="{s[1]}" start.y="{s[0]}" goal.x="{g[1]}" goal.y="{g[0]}"/>'
        for i, (s, g, _) in agents_in_order)
    task = write(os.path.join(work, f"aasipp_task_{n}.xml"),
        f'<?xml version="1.0" ?>\n<root>\n  <agents number="{n}">\n'
        f'    <defaultparameters size="{RADIUS}" movespeed="1" rotationspeed="1" '
        f'start.heading="0" goal.heading="whatever"/>\n{agent_rows}\n  </agents>\n</root>\n')
    # No any-angle moves, 2^k neighbours, no turns, the order above with random re-ordering
    # on failure (as mapf's restarts), no start safe intervals, no log file (unless --check).
    config = write(os.path.join(work, "aasipp_config.xml"),
        '<?xml version="1.0" ?>\n<root>\n  <algorithm>\n'
        '    <allowanyangle>false</allowanyangle>\n'
        f'    <connectedness>{CONNECTEDNESS}</connectedness>\n'
        f'    <prioritization>{"fifo" if peer_order == "same" else "shortest_first"}</prioritization>\n'
        '    <rescheduling>random</rescheduling>\n'
        f'    <timelimit>{limit:g}</timelimit>\n'
        '    <startsafeinterval>0</startsafeinterval>\n'
        '    <planforturns>false</planforturns>\n'
        '    <waitbeforemove>0</waitbeforemove>\n'
        '    <inflatecollisionintervals>0</inflatecollisionintervals>\n'
        '  </algorithm>\n  <options>\n'
        f'    <loglevel>{1 if check else 0}</loglevel>\n'
        '    <logpath />\n    <logfilename />\n'
        '  </options>\n</root>\n')  # logpath and logfilename must be there (empty)
    return task, config

def peer_numbers(out):
    """The Flowtime and Runtime both peers print (None where absent)."""
    numbers = []
    for name in ("Flowtime", "Runtime"):
        m = re.search(name + r":\s*([0-9.eE+-]+)", out)
        numbers.append(float(m.group(1)) if m else None)
    return numbers

KILLED = (137, -9)  # the exit status of a peer killed past its time limit

def aasipp_result(out, err, code):
    solved = re.search(r"Task solved:\s*(\d)", out)
    flow, runtime = peer_numbers(out)
    if code in KILLED:
        return "timeout", None, None, ""
    if not solved:
        return "error", None, None, (out.strip() + err.strip())[-160:]
    if solved.group(1) != "1":
        reached = re.search(r"Agents solved:\s*(\d+)", out)
        return "failed", None, runtime, f"agents solved {reached.group(1) if reached else '?'}"
    return "solved", flow, runtime, ""

def ccbs_config():
    # Optimal CCBS (focal_weight 1) or focal search on the high level (focal_weight > 1),
    # with its enhancements on (cardinal conflicts, disjoint splitting, the greedy heuristic).
    return write(os.path.join(work, "ccbs_config.xml"),
        '<?xml version="1.0" ?>\n<root>\n  <algorithm>\n'
        '    <use_cardinal>true</use_cardinal>\n'
        '    <use_disjoint_splitting>true</use_disjoint_splitting>\n'
        '    <hlh_type>2</hlh_type>\n'
        f'    <connectedness>{CONNECTEDNESS}</connectedness>\n'
        f'    <focal_weight>{focal}</focal_weight>\n'
        f'    <agent_size>{RADIUS}</agent_size>\n'
        f'    <timelimit>{limit:g}</timelimit>\n'
        '    <precision>0.0000001</precision>\n'
        '  </algorithm>\n</root>\n')

def ccbs_grid_files(n, tasks):
    agent_rows = "\n".join(
        f'  <agent start_i="{s[0]}" start_j="{s[1]}" goal_i="{g[0]}" goal_j="{g[1]}"/>'
        for s, g, _ in tasks[:n])
    return write(os.path.join(work, f"ccbs_task_{n}.xml"),
                 f'<?xml version="1.0" ?>\n<root>\n{agent_rows}\n</root>\n')

def ccbs_result(out, err, code):
    found = re.search(r"Soulution found:\s*(\w+)", out)  # sic: the program's spelling
    flow, runtime = peer_numbers(out)
    if code in KILLED:
        return "timeout", None, None, ""
    if not found:
        return "error", None, None, (out.strip() + err.strip())[-160:]
    if found.group(1) != "true":
        return "timeout", None, runtime, ""  # CCBS stops unsolved only at its time limit
    return "solved", flow, runtime, ""

# ---- --check: mapf's validator on a peer's plan (its log file) ----

def aasipp_plan(log_path, plan_path):
    # A section's duration is the wait at its start plus the move (length / speed 1);
    # the moves are written with their exact lengths, the waits as logged (single precision).
    with open(log_path) as f:
        text = f.read()
    agents = []
    for m in re.finditer(r"<agent\b([^>]*)>(.*?)</agent>", text, re.S):
        index = int(re.search(r'\bid="(\d+)"', m.group(1)).group(1))
        path, t = [], 0.0
        for sec in re.finditer(r"<section\b[^>]*>", m.group(2)):
            a = dict(re.findall(r'([\w.]+)="([^"]*)"', sec.group(0)))
            sx, sy, gx, gy = (int(a[key]) for key in ("start.x", "start.y", "goal.x", "goal.y"))
            length = math.hypot(gx - sx, gy - sy)
            if not path:
                path.append({"t": 0, "x": sx, "y": sy})
            wait = float(a["duration"]) - length
            if wait > 1e-5:
                t += wait
                path.append({"t": t, "x": sx, "y": sy})
            if length > 0:
                t += length
                path.append({"t": t, "x": gx, "y": gy})
        agents.append({"id": index, "path": path})
    agents.sort(key=lambda a: a["id"])  # back in the scenario's order
    write(plan_path, json.dumps({"agents": agents}))
    return plan_path

def check_plan(name, n, scen_path, task_xml):
    if name == "aa-sipp":
        plan = aasipp_plan(os.path.join(work, f"aasipp_task_{n}_log.xml"),
                           os.path.join(work, f"aasipp_plan_{n}.json"))
    else:
        plan = (task_xml if mode == "roadmap" else os.path.join(work, f"ccbs_task_{n}.xml"))[:-4] + "_log.xml"
    if mode == "grid":
        cmd = [mapf_bin, "validate", "-m", mp, "-a", scen_path, "-k", str(n), "--neighborhood", str(k)]
    else:
        cmd = [mapf_bin, "validate", "--ccbs-map", os.path.join(instance, "map.xml"), "--ccbs-task", task_xml]
    proc = subprocess.run(cmd + ["--radius", RADIUS, "--continuous", "--json", "--plan", plan],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        js = json.loads(proc.stdout)
    except Exception:
        return "check failed: " + proc.stderr.strip()[-120:]
    if js.get("valid"):
        return f"valid (validator soc {js['soc']:.2f})"
    problems = js.get("errors", []) + [f"{c['kind']} {c['agents']} t={c['t']}" for c in js.get("collisions", [])]
    return f"INVALID ({len(problems)}): " + "; ".join(map(str, problems[:2]))

# ---- the runs and the table ----

Run = collections.namedtuple("Run", "status cpu wall mem soc note solve curve")

def fmt(v, width, digits):
    return f"{v:>{width}.{digits}f}" if v is not None else f"{'-':>{width}}"

def write_grid_maps():
    """den520d in AA-SIPP(m)'s and Continuous-CBS's map formats (rows of 0 and 1 with spaces)."""
    h, w, grid = read_movingai_map(mp)
    rows = "".join(f"      <row>{' '.join(r)}</row>\n" for r in grid)
    aasipp = write(os.path.join(work, "aasipp_map.xml"),
        f'<?xml version="1.0" ?>\n<root>\n  <map>\n    <grid width="{w}" height="{h}">\n'
        + rows + "    </grid>\n  </map>\n</root>\n")
    ccbs = write(os.path.join(work, "ccbs_map.xml"),
        f'<?xml version="1.0" ?>\n<root>\n  <map>\n    <width>{w}</width>\n    <height>{h}</height>\n'
        "    <grid>\n" + rows + "    </grid>\n  </map>\n</root>\n")
    return aasipp, ccbs

def read_tasks(s):
    """The scenario (grid), task file (roadmap) or scene numbered s: its path and its agents."""
    if mode == "grid":
        path = os.path.join(data, "movingai", "scen-random", f"{mapname}-random-{s}.scen")
    elif mode == "roadmap":
        path = os.path.join(instance, f"{s}_task.xml")
    else:
        path = scene
    if not os.path.exists(path):
        sys.exit(f"bench/fleet.sh: {path}: no such file (bench/fetch-data.sh DEST, then MAPF_DATA=DEST)")
    if mode == "grid":
        return path, read_scen(path)
    if mode == "roadmap":
        return path, read_ccbs_tasks(path)
    return path, None  # mapf takes the scene's first n agents (-k) and refuses too large an n

def first_agents(path, n):
    """A roadmap task file of the first n agents (for mapf and Continuous-CBS alike)."""
    if mode != "roadmap":
        return None
    with open(path) as f:
        rows = re.findall(r"<agent\b[^>]*>", f.read())[:n]
    return write(os.path.join(work, f"task_{n}.xml"),
                 '<?xml version="1.0" ?>\n<root>\n' + "\n".join(rows) + "\n</root>\n")

def commands_for(path, n, tasks, task_file, failed):
    """Each solver's command and output reader for the first n agents (not the failed ones)."""
    commands = {}
    if "mapf" not in failed:
        commands["mapf"] = (mapf_command(path, n, task_file), mapf_result)
    if "aa-sipp" in peers and "aa-sipp" not in failed:
        task, config = aasipp_files(n, tasks)
        commands["aa-sipp"] = ([aasipp_bin, task, aasipp_map, config], aasipp_result)
    if "ccbs" in peers and "ccbs" not in failed:
        task = task_file if mode == "roadmap" else ccbs_grid_files(n, tasks)
        commands["ccbs"] = ([ccbs_bin, ccbs_map, task, config_ccbs], ccbs_result)
    return commands

def progress_curve(err):
    """The (seconds, soc) lines of mapf solve --progress."""
    points = []
    for line in err.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[0] == "progress":
            points.append((float(parts[1]), float(parts[2])))
    return points

def run_rounds(commands, order, path, n, task_file):
    """repeat rounds, the solvers in turn (reversed every other round): each solver's runs."""
    runs = {name: [] for name in order}
    for r in range(repeat):
        for name in (order if r % 2 == 0 else order[::-1]):
            cmd, reader = commands[name]
            out, err, cpu, wall, mem, code = timed(cmd, cwd=work)
            status, soc, solve, note = reader(out, err, code)
            if check and name != "mapf" and status == "solved":
                note = check_plan(name, n, path, task_file)
            runs[name].append(Run(status, cpu, wall, mem, soc, note, solve,
                                  progress_curve(err) if name == "mapf" else []))
    return runs

def paired(runs, order):
    """mapf's runs with the one peer's, round by round, where both solved (one peer only)."""
    if len(names) != 2 or len(order) != 2:
        return None
    return [(a, b) if a.status == b.status == "solved" and b.cpu > 0 else None
            for a, b in zip(runs["mapf"], runs[order[1]])]

def print_runs(s, n, lb, runs, order):
    pairs = paired(runs, order)
    for name in order:
        for r, run in enumerate(runs[name]):
            pair = pairs[r] if name == "mapf" and pairs else None
            cpu_ratio = pair[0].cpu / pair[1].cpu if pair else None
            soc_ratio = pair[0].soc / pair[1].soc if pair else None
            print(f"{s:>4} {n:>6} {name:>7} {r + 1:>3} {run.status:>8} {fmt(run.solve, 8, 2)} "
                  f"{run.wall:>8.2f} {run.cpu:>8.2f} {run.mem:>7.0f} {fmt(run.soc, 11, 2)} "
                  f"{fmt(lb, 11, 2)} {fmt(run.soc / lb if run.soc and lb else None, 7, 4)} "
                  f"{fmt(cpu_ratio, 8, 3)} {fmt(soc_ratio, 8, 4)}" + (f"  {run.note}" if run.note else ""),
                  flush=True)
            for t, c in run.curve:
                print(f"       curve {t:>8.3f} s {c:>11.2f}" + (f" {c / lb:>7.4f}" if lb else ""),
                      flush=True)

def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None

def print_medians(s, n, lb, runs, order):
    """Each solver's medians over its runs, and mapf's median ratios over the pairs."""
    pairs = [p for p in (paired(runs, order) or []) if p]
    for name in order:
        rs = runs[name]
        soc = median(run.soc for run in rs)
        ratios = ""
        if name == "mapf" and len(names) == 2 and len(order) == 2:
            ratios = f" {fmt(median(a.cpu / b.cpu for a, b in pairs), 8, 3)} " \
                     f"{fmt(median(a.soc / b.soc for a, b in pairs), 8, 4)}"
        solved = sum(1 for run in rs if run.status == "solved")
        print(f"{s:>4} {n:>6} {name:>7} {'med':>3} {f'{solved}/{len(rs)}':>8} "
              f"{fmt(median(run.solve for run in rs), 8, 2)} {median(run.wall for run in rs):>8.2f} "
              f"{median(run.cpu for run in rs):>8.2f} {median(run.mem for run in rs):>7.0f} "
              f"{fmt(soc, 11, 2)} {fmt(lb, 11, 2)} {fmt(soc / lb if soc and lb else None, 7, 4)}"
              + ratios, flush=True)

peers = []
if aasipp_bin and mode == "grid": peers.append("aa-sipp")
if ccbs_bin and mode != "scene": peers.append("ccbs")
names = ["mapf"] + peers
what = {"grid": f"{mapname}, {k} neighbours", "roadmap": f"roadmap {instance}",
        "scene": f"scene {scene}, roadmap {roadmap}"}[mode]
print(f"mapf {solver}" + (" " + " ".join(params) if params else "")
      + (f" vs {', '.join(peers)}" if peers else "") + (f" (focal_weight {focal})" if "ccbs" in peers else "")
      + f" on {what}, radius sqrt(2)/4, {limit:g} s limit" + (f", {repeat} runs each" if repeat > 1 else ""))
header = f"{'scen':>4} {'agents':>6} {'solver':>7} {'run':>3} {'status':>8} {'solve_s':>8} {'wall_s':>8} " \
         f"{'cpu_s':>8} {'mem_mb':>7} {'soc':>11} {'lower_bd':>11} {'soc/lb':>7} {'cpu/peer':>8} {'soc/peer':>8}"
print(header)
print("-" * len(header))

if mode == "grid":
    mp = os.path.join(data, "movingai", "maps", mapname + ".map")
    aasipp_map, ccbs_map = write_grid_maps()
elif mode == "roadmap":
    ccbs_map = os.path.join(instance, "map.xml")
config_ccbs = ccbs_config() if ccbs_bin else None

best = {}
for s in scens:
    path, tasks = read_tasks(s)
    failed = set()  # solvers that failed a smaller count of this scenario
    for n in agents:
        if tasks is not None and n > len(tasks):
            print(f"{s:>4} {n:>6}  (the task file has {len(tasks)} agents)")
            continue
        task_file = first_agents(path, n)
        commands = commands_for(path, n, tasks, task_file, failed)
        if not commands:
            continue
        order = [name for name in names if name in commands]
        runs = run_rounds(commands, order, path, n, task_file)
        lb = sum(t[2] for t in tasks[:n]) if mode == "grid" else None
        print_runs(s, n, lb, runs, order)
        if repeat > 1:
            print_medians(s, n, lb, runs, order)
        for name in order:
            if sum(1 for run in runs[name] if run.status == "solved") * 2 > len(runs[name]):
                best[(s, name)] = max(best.get((s, name), 0), n)
            elif not keep_going:
                failed.add(name)
print("largest agent count solved (by the majority of runs): "
      + "; ".join(f"scen {s} {name} {best.get((s, name), 0)}" for s in scens for name in names
                  if mode != "scene" or name == "mapf"))
if not os.environ.get("FLEET_KEEP"): shutil.rmtree(work, ignore_errors=True)
else: print("inputs kept in " + work)
EOF
