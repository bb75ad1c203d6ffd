#!/usr/bin/python3
"""An optimizer comparison over a seeded scenario set: the constrained-end Dubins optimizers of
thesis ch. 2 (bracketing, parabolic interpolation, NLopt, Ipopt, the global search) on the same
seeded 3-target scenarios, run by the experiment runner into a results database, read back as a
pandas DataFrame, summarized and drawn as a box plot of path length.

From the top of the repository, after the build:

    PYTHONPATH=build/python /usr/bin/python3 python/examples/optimizer_comparison.py --out optimizers.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt

import sensepath

OPTIMIZERS = ["dubins-bracket", "dubins-parabola", "dubins-nlopt", "dubins-ipopt", "dubins-global"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="optimizers.png", help="figure file (PNG, PDF, SVG, ...)")
    parser.add_argument("--db", default="optimizers.sqlite",
                        help="results database (re-running reuses its finished runs)")
    parser.add_argument("--count", type=int, default=30, help="scenarios in the seeded set")
    parser.add_argument("--planners", default=",".join(OPTIMIZERS),
                        help="comma-separated planners to compare")
    parser.add_argument("--jobs", type=int, default=1,
                        help="runs in parallel (Ipopt's own solves take turns: its linear solver, "
                             "the sequential MUMPS, cannot run two at once)")
    args = parser.parse_args()

    config = {
        "name": "optimizers",
        "scenarios": {"generate": {"targets": 3, "count": args.count, "seed": 2003}},
        "planners": args.planners.split(","),
        "time_limit_s": 20,
    }
    summary = sensepath.run_experiment(config, args.db, jobs=args.jobs)
    print(f"{summary.ran} runs done, {summary.skipped} already in {args.db}, "
          f"{summary.not_ok} stopped by a limit")

    runs = sensepath.load_runs(args.db)
    runs = runs[runs["experiment"] == "optimizers"]
    print(runs.groupby("label")[["length_rt", "wall_s", "evaluations"]].agg(["mean", "std"]).round(4))
    # Each optimizer against the shortest path any of them found on the same scenario.
    best = runs.groupby("scenario_id")["length_rt"].transform("min")
    runs = runs.assign(above_best_rt=runs["length_rt"] - best)
    print(runs.groupby("label")["above_best_rt"].describe().round(4))

    order = config["planners"]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), constrained_layout=True)
    for ax, column, label in [(axes[0], "length_rt", "path length (Rt)"),
                              (axes[1], "above_best_rt", "above the best of all (Rt)")]:
        ax.boxplot([runs.loc[runs["label"] == name, column] for name in order], labels=order)
        ax.set(ylabel=label, title=f"{args.count} seeded 3-target scenarios")
        ax.tick_params(axis="x", rotation=20)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
