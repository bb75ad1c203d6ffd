#!/usr/bin/python3
"""A path-length surface study (thesis §2.3, Fig. 2.9): over a seeded set of two-target
scenarios, the length surface of the linkage parameterization over the angles phi of its two
segments, how rugged each surface is, and how that goes with the distance between the targets.
The figure shows the surfaces of the pair farthest apart and of the closest pair, and the
roughness of every pair against its separation.

From the top of the repository, after the build:

    PYTHONPATH=build/python /usr/bin/python3 python/examples/surface_study.py --out surface.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import numpy as np

import sensepath


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="surface.png", help="figure file (PNG, PDF, SVG, ...)")
    parser.add_argument("--count", type=int, default=40, help="seeded two-target scenarios")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--points", type=int, default=120, help="grid points per angle")
    args = parser.parse_args()

    scenarios = sensepath.generate(2, args.count, seed=args.seed)
    surfaces, separation, jumps, variation = [], [], [], []
    for s in scenarios:
        land = sensepath.landscape(s, "linkage", dims=(0, 1), points=args.points)
        rough = land.roughness()
        surfaces.append(land)
        separation.append(np.linalg.norm(s.targets[0] - s.targets[1]) / s.turn_radius)
        jumps.append(rough.jumps_per_line)
        variation.append(rough.total_variation_rt)
    separation, jumps = np.array(separation), np.array(jumps)
    half = separation >= np.median(separation)
    print(f"{args.count} seeded pairs, {args.points} x {args.points} grid points each")
    print(f"targets farther apart than the median ({np.median(separation):.2f} Rt): "
          f"{jumps[half].mean():.2f} jumps per grid line, total variation "
          f"{np.mean(np.array(variation)[half]):.1f} Rt per line")
    print(f"targets closer together: {jumps[~half].mean():.2f} jumps per grid line, total "
          f"variation {np.mean(np.array(variation)[~half]):.1f} Rt per line")

    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6), constrained_layout=True)
    for ax, k, name in [(axes[0], int(np.argmax(separation)), "farthest pair"),
                        (axes[1], int(np.argmin(separation)), "closest pair")]:
        land, rt = surfaces[k], scenarios[k].turn_radius
        length_rt = land.values / rt  # values is a numpy view of the landscape, no copy
        j, i = np.unravel_index(np.argmin(length_rt), length_rt.shape)
        mesh = ax.pcolormesh(land.axis0, land.axis1, length_rt, shading="nearest", cmap="viridis")
        ax.plot(land.axis0[i], land.axis1[j], "r*", markersize=12, label="grid minimum")
        ax.set(title=f"{name}, {separation[k]:.2f} Rt apart: {jumps[k]:.2f} jumps per line",
               xlabel="phi of segment 1 (rad)", ylabel="phi of segment 2 (rad)")
        ax.legend(loc="upper right", fontsize="small")
        fig.colorbar(mesh, ax=ax, label="path length (Rt)")
    axes[2].plot(separation, jumps, "o")
    axes[2].set(xlabel="distance between the targets (Rt)", ylabel="jumps per grid line",
                title=f"roughness of {args.count} seeded pairs")
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
