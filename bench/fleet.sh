#!/bin/sh
# Fleets in continuous space: sipp-pp (prioritized planning with continuous SIPP) on den520d
# with 8 neighbours and discs of radius sqrt(2)/4, at 100, 200, 500 and 1,000 agents (the
# first N agents of each MovingAI random scenario).
#
# Usage: bench/fleet.sh [--agents A,B,...] [--scens 1,2,...] [--time SEC] [--neighborhood K]
#                       [--map NAME] [--param KEY=VALUE]... [--solver NAME] [--curve]
#   --agents LIST   agent counts (default 100,200,500,1000)
#   --scens LIST    scenario numbers of MAP-random-N.scen (default 1)
#   --time SEC      time limit per run (default 60)
#   --neighborhood K  grid moves (default 8)
#   --map NAME      a MovingAI map of MAPF_DATA/movingai/maps (default den520d)
#   --param K=V     a solver parameter (repeatable), e.g. --param order=longest-first
#   --solver NAME   sipp-pp (default) or sipp-lns (anytime: the rows also show its first
#                   plan's soc / lower bound and its iterations)
#   --curve         (sipp-lns) after each row, the sum of costs as it fell (mapf solve
#                   --progress): seconds, soc, soc / lower bound
# Environment:
#   MAPF_BIN   mapf binary (default build/mapf, built in Release if missing)
#   MAPF_DATA  the data folder (see bench/data-dir.sh): movingai/maps and movingai/scen-random
# Prints one row per run: status, the solver's own wall-clock seconds (runtime_s), wall-clock
# and CPU seconds of the whole `mapf solve` process (reading the map, the solver, and the
# validator that checks the plan), its peak memory, the sum of costs, the
# lower bound (the sum of the agents' single-agent shortest times: the scenario's optimal
# lengths, octile distances without corner cutting, which is what a disc of radius sqrt(2)/4
# may do with 8 neighbours, at speed 1) and their ratio.
set -e
cd "$(dirname "$0")/.."
ROOT=$(pwd)
MAPF_BIN=${MAPF_BIN:-$ROOT/build/mapf}
. bench/data-dir.sh
if [ ! -x "$MAPF_BIN" ]; then
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build --target mapf -j2 >/dev/null
fi
exec python3 - "$MAPF_BIN" "$MAPF_DATA" "$@" <<'EOF'
import json, os, subprocess, sys, tempfile, time

mapf_bin, data = sys.argv[1], sys.argv[2]
args = sys.argv[3:]
agents, scens, limit, k, mapname, params = [100, 200, 500, 1000], [1], 60.0, 8, "den520d", []
solver, curve = "sipp-pp", False
i = 0
while i < len(args):
    a = args[i]
    if a == "--agents": agents = [int(x) for x in args[i + 1].split(",")]; i += 2
    elif a == "--scens": scens = [int(x) for x in args[i + 1].split(",")]; i += 2
    elif a == "--time": limit = float(args[i + 1]); i += 2
    elif a == "--neighborhood": k = int(args[i + 1]); i += 2
    elif a == "--map": mapname = args[i + 1]; i += 2
    elif a == "--param": params.append(args[i + 1]); i += 2
    elif a == "--solver": solver = args[i + 1]; i += 2
    elif a == "--curve": curve = True; i += 1
    else: sys.exit("bench/fleet.sh: unknown argument " + a)

RADIUS = "0.35355339059327373"  # sqrt(2)/4
mp = os.path.join(data, "movingai", "maps", mapname + ".map")

def optimal_lengths(scen):
    rows = []
    with open(scen) as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 9 and parts[0] != "version":
                rows.append(float(parts[8]))
    return rows

def run(scen, n):
    cmd = [mapf_bin, "solve", "-m", mp, "-a", scen, "-k", str(n), "--neighborhood", str(k),
           "--radius", RADIUS, "--solver", solver, "--time-limit", str(limit), "--stats-json"]
    if curve:
        cmd.append("--progress")
    for p in params:
        cmd += ["--param", p]
    # The child's own CPU time and peak memory (os.wait4), stderr through a file.
    with tempfile.TemporaryFile(mode="w+") as errf:
        t0 = time.time()
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=errf, text=True)
        out = proc.stdout.read()
        _, _, usage = os.wait4(proc.pid, 0)
        wall = time.time() - t0
        proc.returncode = 0  # reaped by wait4
        errf.seek(0)
        err = errf.read()
    return out, err, wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024

anytime = solver == "sipp-lns"
print(f"{solver} on {mapname}, {k} neighbours, radius sqrt(2)/4, {limit:g} s limit"
      + (", " + " ".join(params) if params else ""))
header = f"{'scen':>4} {'agents':>6} {'status':>8} {'solve_s':>8} {'wall_s':>8} {'cpu_s':>8} {'mem_mb':>7} " \
         f"{'soc':>11} {'lower_bd':>11} {'soc/lb':>7}" + (f" {'init/lb':>7} {'iters':>7}" if anytime else "")
print(header)
print("-" * len(header))
for s in scens:
    scen = os.path.join(data, "movingai", "scen-random", f"{mapname}-random-{s}.scen")
    if not os.path.exists(scen):
        sys.exit(f"bench/fleet.sh: {scen}: no such file (bench/fetch-data.sh DEST, then MAPF_DATA=DEST)")
    lengths = optimal_lengths(scen)
    for n in agents:
        if n > len(lengths):
            print(f"{s:>4} {n:>6}  (the scenario has {len(lengths)} agents)")
            continue
        out, err, wall, cpu, mem = run(scen, n)
        try:
            js = json.loads(out.strip().splitlines()[-1])
        except Exception:
            print(f"{s:>4} {n:>6} {'error':>8} {'-':>8} {wall:>8.2f} {cpu:>8.2f}  {err.strip()[-160:]}")
            continue
        lb = sum(lengths[:n])
        soc = js.get("soc")
        status = js.get("status", "?")
        if soc is not None and not js.get("validated"):
            status = "invalid"
        soc_text = f"{soc:>11.2f}" if soc is not None else f"{'-':>11}"
        ratio = f"{soc / lb:>7.4f}" if soc is not None else f"{'-':>7}"
        solve = js.get("runtime_s", 0)
        extra = ""
        if anytime:
            init = js.get("initial_soc")
            extra = (f" {init / lb:>7.4f}" if init is not None else f" {'-':>7}") + \
                    f" {js.get('iterations', 0):>7}"
        print(f"{s:>4} {n:>6} {status:>8} {solve:>8.2f} {wall:>8.2f} {cpu:>8.2f} {mem:>7.0f} {soc_text} "
              f"{lb:>11.2f} {ratio}{extra}", flush=True)
        if curve:
            for line in err.splitlines():
                parts = line.split()
                if len(parts) == 3 and parts[0] == "progress":
                    t, c = float(parts[1]), float(parts[2])
                    print(f"       curve {t:>8.3f} s {c:>11.2f} {c / lb:>7.4f}", flush=True)
EOF
