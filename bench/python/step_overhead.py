#!/usr/bin/env python3
"""What a planner step costs through the Python module against the same step
in C++ (the target: no more than 5% at a 10 ms budget). Both time the
same Planner.act on the same belief: C++ with the steady clock around
RobotPlanner::Act (actsee._time_act), Python with time.perf_counter around
the bound call. Prints one JSON object.

  PYTHONPATH=build/default/python /usr/bin/python3 bench/python/step_overhead.py \
      [--scenario scenarios/case1.yaml] [--time-ms 10] [--steps 200] [--trials N]
"""
import argparse
import json
import statistics
import sys
import time

import actsee


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="scenarios/case1.yaml")
    ap.add_argument("--table", default="builtin:synthetic")
    ap.add_argument("--time-ms", type=int, default=10)
    ap.add_argument("--trials", type=int, default=None, help="a trial budget instead of --time-ms")
    ap.add_argument("--steps", type=int, default=200)
    args = ap.parse_args()
    budget = dict(trials=args.trials) if args.trials else dict(time_ms=args.time_ms)
    try:
        planner = actsee.Planner(args.table, args.scenario, "despot", seed=1, **budget)
    except actsee.Error as e:
        print(f"step_overhead: {e}", file=sys.stderr)
        return 1
    belief = planner.new_belief()
    planner.act(belief)  # warm the model's memos and the node pools
    rounds = []
    # Alternate the two in rounds so that a change in the machine's load
    # falls on both alike.
    for _ in range(10):
        n = max(1, args.steps // 10)
        cpp = actsee._time_act(planner, belief, n)
        py = []
        for _ in range(n):
            started = time.perf_counter()
            planner.act(belief)
            py.append((time.perf_counter() - started) * 1000.0)
        rounds.append((cpp, py))
    cpp = [x for c, _ in rounds for x in c]
    py = [x for _, p in rounds for x in p]
    cpp_mean, py_mean = statistics.fmean(cpp), statistics.fmean(py)
    print(json.dumps({
        "scenario": args.scenario,
        "budget": budget,
        "steps": len(cpp),
        "cpp_ms_per_step": cpp_mean,
        "python_ms_per_step": py_mean,
        "cpp_median_ms": statistics.median(cpp),
        "python_median_ms": statistics.median(py),
        "overhead_percent": 100.0 * (py_mean - cpp_mean) / cpp_mean,
    }))
    return 0


if __name__ == "__main__":
    sys.exit(main())
