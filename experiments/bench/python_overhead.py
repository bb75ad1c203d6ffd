#!/usr/bin/python3
"""What a call of sensepath.plan() from Python costs beyond the C++ planner call.

Targets: at most 5 % for `optimal` at 400 ft on 1,000 seeded 3-target scenarios, and at most
5 microseconds per call for `potential-single` with the Scenario already built.

The C++ time of a call is the plan's own stats.wall_s, which the library takes around
Planner::Plan. Everything else the Python call costs (the keyword arguments, building the
planner from the registry, releasing and taking back the GIL, the Plan object, the loop itself)
counts as overhead, so the overhead is an upper bound. Each measurement is repeated and the
median is given, as the machine may be shared.

    PYTHONPATH=build/python /usr/bin/python3 experiments/bench/python_overhead.py [--repeats 5]
"""

import argparse
import statistics
import time

import sensepath


def timed(scenarios, planner, **settings):
    """(wall time of the Python loop, sum of the plans' own C++ times), s."""
    cpp = 0.0
    start = time.perf_counter()
    for s in scenarios:
        cpp += sensepath.plan(s, planner, **settings).stats.wall_s
    return time.perf_counter() - start, cpp


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--count", type=int, default=1000, help="seeded scenarios")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=5, help="runs of each measurement")
    args = parser.parse_args()
    scenarios = sensepath.generate(3, args.count, seed=args.seed)
    timed(scenarios[:50], "optimal", step=400)  # warm caches and the allocator

    ratios, python_s, cpp_s = [], [], []
    for _ in range(args.repeats):
        total, cpp = timed(scenarios, "optimal", step=400)
        ratios.append((total - cpp) / cpp)
        python_s.append(total)
        cpp_s.append(cpp)
    ratio = statistics.median(ratios)
    print(f"optimal, 400 ft, {args.count} scenarios: Python {statistics.median(python_s):.4f} s, "
          f"C++ {statistics.median(cpp_s):.4f} s, overhead {100 * ratio:.2f} % "
          f"(target <= 5 %: {'met' if ratio <= 0.05 else 'MISSED'})")

    # A potential-single plan takes microseconds, so one preemption of a busy machine can
    # double a block's time: many blocks, and their median.
    per_call, cpp_us = [], []
    for _ in range(10 * args.repeats):
        total, cpp = timed(scenarios, "potential-single")
        per_call.append((total - cpp) / len(scenarios) * 1e6)
        cpp_us.append(cpp / len(scenarios) * 1e6)
    overhead = statistics.median(per_call)
    print(f"potential-single, prebuilt scenarios, {10 * args.repeats} x {args.count} calls: C++ "
          f"{statistics.median(cpp_us):.2f} us per call, overhead {overhead:.2f} us per call "
          f"(target <= 5 us: {'met' if overhead <= 5 else 'MISSED'})")


if __name__ == "__main__":
    main()
