"""mapf.solve releases the GIL: other Python threads run while a solver searches."""
import threading
import time

import mapf


def test_the_main_thread_runs_during_a_solve():
    # Four agents reversing their order in a corridor with one side pocket: no plan exists,
    # which CBS cannot prove (as it proves a swap in a 1x2 corridor), so it searches until its
    # time limit.
    problem = mapf.Problem.from_grid(["......", "@@.@@@"], [(0, 0), (1, 0), (2, 0), (3, 0)],
                                     [(5, 0), (4, 0), (3, 0), (2, 0)])
    window = {}

    def solve():
        window["start"] = time.monotonic()
        window["result"] = mapf.solve(problem, "cbs", time_limit=0.5)
        window["end"] = time.monotonic()

    worker = threading.Thread(target=solve)
    stamps = []
    worker.start()
    while worker.is_alive():
        stamps.append(time.monotonic())
    worker.join()

    assert window["result"].status == "timeout"
    start, end = window["start"], window["end"]
    assert end - start >= 0.5
    inside = [t for t in stamps if start < t < end]
    # Holding the GIL, the solve would have frozen this loop for its whole duration.
    assert inside and inside[-1] - inside[0] > 0.5 * (end - start)


def test_solves_in_threads_give_the_same_plans(empty8):
    problem = empty8(6)
    expected = mapf.solve(problem, "cbsh", 20)
    results = [None] * 4

    def solve(i):
        results[i] = mapf.solve(problem, "cbsh", 20)

    threads = [threading.Thread(target=solve, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(r.solved and r.soc == expected.soc for r in results)
