"""Every thesis figure of chapters 2-4 that sensepath reproduces, and the lower-bound figure
beyond it, drawn from the experiment databases.

Each figure function takes the loaded experiments and returns (matplotlib figure, caption).
Statistics (means, sigma, the 99.7 % bound of thesis §4.1.2, paired differences, the §4.2.1
fit) come from `sensepath report`, so they have one implementation (experiments/src/stats.cc);
the runs themselves (paths, histograms, tree depths) come from `sensepath report --runs`, so the
filter of superseded runs and the list of columns are report's too.
A figure whose planners have no runs in the database yet is still written, from whatever data
exists, and its caption names the planners without runs. Nothing is ever made up.
"""

import csv
import io
import json
import math
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


class Experiment:
    """One config's database plus what the config asked for (`experiment --dry-run`)."""

    def __init__(self, sensepath, config, db, quick, extra_args=()):
        self.sensepath = sensepath
        self.config = config
        self.db = db
        self.quick = quick
        self.meta = json.loads(
            subprocess.run([sensepath, "experiment", config, "--dry-run", *extra_args], check=True,
                           capture_output=True, text=True).stdout)
        self.name = self.meta["name"]
        # The runs `sensepath report` counts (a run repeated under a new run key counts once,
        # the latest), every column, as JSON Lines: report owns that filter and the columns.
        text = subprocess.run([sensepath, "report", "--db", db, "--runs", "--format", "json"],
                              check=True, capture_output=True, text=True).stdout
        self._rows = [json.loads(line) for line in text.splitlines() if line.strip()]
        self._reports = {}

    # Labels in config order that have data; and those wanted (default: every one the config
    # lists) that have none.
    def labels(self):
        present = {r["label"] for r in self._rows}
        order = [p["label"] for p in self.meta["planners"]]
        return [l for l in order if l in present] + sorted(present - set(order))

    def missing(self, wanted=None):
        if wanted is None:
            wanted = [p["label"] for p in self.meta["planners"]]
        return [w for w in wanted if w not in self.labels()]

    def rows(self, label=None, step=None, targets=None, usable=True):
        out = []
        for r in self._rows:
            if label is not None and r["label"] != label:
                continue
            if step is not None and abs(r["step_rad"] - step) > 1e-6:
                continue
            if targets is not None and r["targets"] != targets:
                continue
            if usable and not r["senses_all"]:
                continue
            out.append(r)
        return out

    def _report(self, *args):
        key = tuple(args)
        if key not in self._reports:
            text = subprocess.run([self.sensepath, "report", "--db", self.db, "--format", "csv",
                                   *args], check=True, capture_output=True, text=True).stdout
            self._reports[key] = list(csv.DictReader(io.StringIO(text)))
        return self._reports[key]

    def stats(self, metric="length_rt"):
        """Rows of `sensepath report`: planner, step_rad, targets, runs, mean_<metric>, ..."""
        out = []
        for r in self._report("--metric", metric):
            out.append({"label": r["planner"], "step": float(r["step_rad"]),
                        "targets": int(r["targets"]), "runs": int(r["runs"]),
                        "not_ok": int(r["not_ok"]), "mean": float(r["mean_" + metric]),
                        "std": float(r["std"]), "bound": float(r["bound_99.7"])})
        return out

    def paired(self, a, b, metric="length_rt"):
        try:
            rows = self._report("--metric", metric, "--paired", a + "," + b)
        except subprocess.CalledProcessError:
            return []
        return [{"step": float(r["step_rad"]), "targets": int(r["targets"]),
                 "n": int(r["pairs"]), "mean": float(r["mean_d_" + metric]),
                 "std": float(r["std"]), "m3s": float(r["mean+3sd"])} for r in rows]

    def pdf(self, label, step, targets, metric="length_rt"):
        """The 5,000-bin z-score pdf of one group, from `sensepath report --pdf` (§4.1.2)."""
        rows = self._report("--metric", metric, "--pdf", label, "--pdf-step", repr(step),
                            "--pdf-targets", str(targets))
        return (np.array([float(r["z"]) for r in rows]),
                np.array([float(r["density"]) for r in rows]),
                np.array([float(r["cumulative"]) for r in rows]))

    def fit(self, metric="length_rt"):
        rows = self._report("--metric", metric, "--fit")
        return [{"label": r["planner"], "targets": int(r["targets"]), "a": float(r["a"]),
                 "b": float(r["b (zero step)"]), "min_step": float(r["min_step"]),
                 "mean_min": float(r["mean_at_min_step"]), "gap": float(r["gap_%"])}
                for r in rows]

    def table(self, flag):
        """Rows of `sensepath report --bounds` or `--progress` (JSON Lines): the bound tables."""
        key = (flag,)
        if key not in self._reports:
            text = subprocess.run([self.sensepath, "report", "--db", self.db, flag, "--format",
                                   "json"], check=True, capture_output=True, text=True).stdout
            self._reports[key] = [json.loads(line) for line in text.splitlines() if line.strip()]
        return self._reports[key]

    def describe(self, labels=None, rows=None):
        """What was run, for a caption."""
        rows = self._rows if rows is None else rows
        labels = labels if labels is not None else self.labels()
        if not rows:
            return (f"Ran config {self.name}{' (QUICK)' if self.quick else ''}: no runs (it lists "
                    f"{self.meta['scenarios']} scenarios, steps "
                    f"{fmt_list(round(s, 3) for s in self.meta['steps_rad'])} rad).")
        scen = sorted({r["scenario_hash"] for r in rows})
        targets = sorted({r["targets"] for r in rows})
        steps = sorted({round(r["step_rad"], 3) for r in rows})
        limit = self.meta.get("time_limit_s", 0)
        not_ok = sum(1 for r in rows if r["status"] != "ok")
        text = (f"Ran config {self.name}{' (QUICK)' if self.quick else ''}: "
                f"{len(scen)} scenarios, {len(rows)} runs, targets {fmt_list(targets)}, "
                f"planners {fmt_list(labels) or 'none'}, steps {fmt_list(steps)} rad, "
                f"time limit {limit:g} s per run ({not_ok} runs stopped by a limit or failed).")
        return text


def fmt_list(values):
    return ", ".join(str(v) for v in values)


def missing_note(missing):
    if not missing:
        return ""
    return " No runs of: " + ", ".join(missing) + "."


# ---------------------------------------------------------------------------------------------
# Paths: fly the segments of a plan (docs/formats.md: L/R at the turn radius, S straight).

def pose_along(plan, s_query=None, samples_per_rt=40):
    """Points of the path, and the pose at arc length s_query if given."""
    st = plan["start"]
    x, y, h = st["x"], st["y"], st["heading"]
    r = plan["turn_radius"]
    pts = [(x, y)]
    s = 0.0
    pose_at = None
    for seg in plan["segments"]:
        length = seg["length"]
        n = max(2, int(math.ceil(length / r * samples_per_rt)))
        for i in range(1, n + 1):
            ds = length * i / n
            px, py, ph = advance(x, y, h, seg["kind"], ds, r)
            pts.append((px, py))
            if s_query is not None and pose_at is None and s + ds >= s_query - 1e-9:
                pose_at = advance(x, y, h, seg["kind"], s_query - s, r)
        x, y, h = advance(x, y, h, seg["kind"], length, r)
        s += length
    if s_query is not None and pose_at is None:
        pose_at = (x, y, h)
    return np.array(pts), pose_at


def advance(x, y, h, kind, ds, r):
    if kind == "S":
        return x + ds * math.cos(h), y + ds * math.sin(h), h
    d = 1.0 if kind == "L" else -1.0
    h1 = h + d * ds / r
    return x + d * r * (math.sin(h1) - math.sin(h)), y - d * r * (math.cos(h1) - math.cos(h)), h1


def footprint_polygon(sensor):
    if sensor.get("type", "rectangle") == "rectangle":
        a, c = sensor["along_track"] / 2, sensor["cross_track"] / 2
        return [(a, c), (-a, c), (-a, -c), (a, -c)]
    return [tuple(v) for v in sensor["vertices"]]


def draw_plan(ax, row, color="C0", label=None, footprints=True):
    scenario = json.loads(row["scenario_json"])
    plan = json.loads(row["path_json"])
    pts, _ = pose_along(plan)
    ax.plot(pts[:, 0], pts[:, 1], color=color, lw=1.6, label=label)
    if footprints:
        poly = footprint_polygon(scenario.get("sensor", {"along_track": 820, "cross_track": 2000}))
        for v in plan.get("visits", []):
            _, (px, py, ph) = pose_along(plan, v["s"])
            c, s = math.cos(ph), math.sin(ph)
            world = [(px + c * bx - s * by, py + s * bx + c * by) for bx, by in poly]
            world.append(world[0])
            w = np.array(world)
            ax.fill(w[:, 0], w[:, 1], color=color, alpha=0.15)
            ax.plot(w[:, 0], w[:, 1], color=color, lw=0.6)
    return scenario, plan


def draw_scenario(ax, scenario):
    v = scenario["vehicle"]
    t = np.array(scenario["targets"])
    ax.plot(t[:, 0], t[:, 1], "k*", ms=10, label="targets")
    r = v.get("turn_radius", 1700.0)
    ax.annotate("", xy=(v["x"] + 0.4 * r * math.cos(v["heading"]),
                        v["y"] + 0.4 * r * math.sin(v["heading"])),
                xytext=(v["x"], v["y"]), arrowprops=dict(arrowstyle="->", lw=1.5))
    ax.set_aspect("equal")
    ax.set_xlabel("x (ft)")
    ax.set_ylabel("y (ft)")


def set_log_if_positive(ax):
    """Log y axis when every plotted value is positive (times of fast planners can be 0)."""
    ys = [y for line in ax.get_lines() for y in np.atleast_1d(line.get_ydata())]
    ys += [p.get_height() for p in ax.patches if hasattr(p, "get_height")]
    if ys and min(ys) > 0:
        ax.set_yscale("log")


def no_data(ax, text):
    ax.text(0.5, 0.5, text, ha="center", va="center", wrap=True, transform=ax.transAxes)
    ax.set_xticks([])
    ax.set_yticks([])


def path_figure(exp, number, label, title, pick=0, fallback=False):
    fig, ax = plt.subplots(figsize=(6, 5.5))
    rows = exp.rows(label=label)
    used = label
    note = ""
    if not rows and fallback and exp.labels():
        used = exp.labels()[0]
        rows = exp.rows(label=used)
        note = f" {label} has no data, so the path shown is {used}'s."
    if not rows:
        no_data(ax, f"No data: planner '{label}' has no runs.")
        caption = (f"Thesis Fig. {number}: {title}. Not drawn: {label} has no runs."
                   + missing_note([label]) + " " + exp.describe())
        return fig, caption
    row = rows[pick % len(rows)]
    scenario, plan = draw_plan(ax, row, label=used)
    draw_scenario(ax, scenario)
    ax.set_title(f"Fig. {number}: {used}, {row['length_rt']:.2f} Rt")
    ax.legend(loc="best", fontsize=8)
    caption = (f"Thesis Fig. {number}: {title}. Planner {used}, scenario {row['scenario_id']}, "
               f"step {row['step_rad']:.3f} rad, length {row['length_rt']:.3f} Rt, status "
               f"{row['status']}; footprints at each target's first sensing.{note} "
               + exp.describe(rows=[row], labels=[used]))
    return fig, caption


# ---------------------------------------------------------------------------------------------
# Statistics figures.

def preferred(exp, wanted):
    """The first wanted label with data, else the first label with data."""
    for w in wanted:
        if w in exp.labels():
            return w
    return exp.labels()[0] if exp.labels() else None


def fig4_1(exps):
    exp = exps["step-size"]
    label = preferred(exp, ["lrta"])
    fig, ax = plt.subplots(figsize=(6, 4))
    if label is None:
        no_data(ax, "No data.")
        return fig, "Thesis Fig. 4.1: histogram of path lengths. No data." + missing_note(exp.missing())
    step = min(r["step_rad"] for r in exp.rows(label=label))
    x = [r["length_rt"] for r in exp.rows(label=label, step=step)]
    ax.hist(x, bins=max(10, min(60, len(x) // 5)), color="C0", edgecolor="k", lw=0.3)
    ax.set_xlabel("path length (Rt)")
    ax.set_ylabel("number of scenarios")
    ax.set_title(f"Fig. 4.1: path lengths, {label}, step {step:.3f} rad")
    caption = (f"Thesis Fig. 4.1: bimodal path-length data (histogram), {label} at step "
               f"{step:.3f} rad (thesis: LRTA*)." + missing_note(exp.missing(["lrta"])) + " "
               + exp.describe(labels=[label], rows=exp.rows(label=label, step=step)))
    return fig, caption


def fig4_2(exps):
    exp = exps["step-size"]
    label = preferred(exp, ["lrta"])
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.8))
    if label is None:
        for ax in axes:
            no_data(ax, "No data.")
        return fig, "Thesis Fig. 4.2: short and long paths. No data." + missing_note(exp.missing())
    step = min(r["step_rad"] for r in exp.rows(label=label))
    rows = sorted(exp.rows(label=label, step=step), key=lambda r: r["length_rt"])
    picks = [rows[len(rows) // 10], rows[-1 - len(rows) // 10]]
    for ax, row, what in zip(axes, picks, ["short", "long"]):
        scenario, _ = draw_plan(ax, row, label=label)
        draw_scenario(ax, scenario)
        ax.set_title(f"{what}: {row['length_rt']:.2f} Rt")
    caption = (f"Thesis Fig. 4.2: a short and a long path (10th and 90th percentile of length), "
               f"{label} at step {step:.3f} rad, scenarios {picks[0]['scenario_id']} and "
               f"{picks[1]['scenario_id']}." + missing_note(exp.missing(["lrta"])) + " "
               + exp.describe(labels=[label], rows=rows))
    return fig, caption


def fig4_3(exps):
    exp = exps["step-size"]
    label = preferred(exp, ["lrta"])
    fig, ax = plt.subplots(figsize=(6, 4))
    if label is None:
        no_data(ax, "No data.")
        return fig, "Thesis Fig. 4.3: pdf. No data." + missing_note(exp.missing())
    step = min(r["step_rad"] for r in exp.rows(label=label))
    x = np.array([r["length_rt"] for r in exp.rows(label=label, step=step)])
    st = [s for s in exp.stats() if s["label"] == label and abs(s["step"] - step) < 1e-3][0]
    mu, sd = st["mean"], st["std"]
    if sd > 0:
        z = (x - mu) / sd
        targets = exp.rows(label=label, step=step)[0]["targets"]
        zc, _, cum = exp.pdf(label, step, targets)  # P_i = f_i / (N dz_i), sum P_i dz_i
        dz = zc[1] - zc[0] if len(zc) > 1 else 1.0
        a = (st["bound"] - mu) / sd
        z0 = max(-mu / sd, zc[0] - dz / 2)  # lower end of the interval: length 0
        ax.hist(z, bins=min(40, max(5, len(x) // 5)), density=True, color="C0", alpha=0.6,
                label="pdf (coarse bins, for display)")
        ax.axvspan(z0, a, color="C1", alpha=0.15, label="99.7 % region")
        ax.axvline(a, color="C1", lw=1.2)
        ax.set_xlabel("z = (length - mean) / sigma")
        ax.set_ylabel("P(z)")
        ax2 = ax.twinx()
        ax2.step(zc + dz / 2, cum, where="post", color="C3", lw=1.0,
                 label="sum P_i dz_i, 5,000 bins")
        ax2.axhline(0.997, color="C3", lw=0.6, ls=":")
        ax2.set_ylim(0, 1.05)
        ax2.set_ylabel("cumulative probability")
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        ax.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper left")
    ax.set_title(f"Fig. 4.3: {label}, step {step:.3f} rad, 99.7 % bound {st['bound']:.2f} Rt")
    caption = (f"Thesis Fig. 4.3: the normalised pdf of z-scores (5,000-bin histogram, §4.1.2) of "
               f"the Fig. 4.1 data with the one-sided 99.7 % region [0, {st['bound']:.3f} Rt] "
               f"(mean {mu:.3f} Rt, sigma {sd:.3f} Rt); thesis example: 99 % below 7.62 Rt."
               + missing_note(exp.missing(["lrta"])) + " "
               + exp.describe(labels=[label], rows=exp.rows(label=label, step=step)))
    return fig, caption


def series_vs_step(ax, exp, labels, metric, ylabel, bound=True, targets=None, outside=False):
    stats = exp.stats(metric)
    drawn = []
    for i, label in enumerate(labels):
        s = sorted([r for r in stats if r["label"] == label and
                    (targets is None or r["targets"] == targets)], key=lambda r: r["step"])
        if not s:
            continue
        x = [r["step"] for r in s]
        ax.plot(x, [r["mean"] for r in s], "o-", color=f"C{i}", label=f"{label} mean")
        if bound:
            ax.plot(x, [r["bound"] for r in s], "--", color=f"C{i}", lw=0.9,
                    label=f"{label} 99.7 % bound")
        drawn.append(label)
    ax.set_xlabel("step dpsi (rad)")
    ax.set_ylabel(ylabel)
    if drawn and outside:  # below the axes, never over the curves
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
    elif drawn:
        ax.legend(fontsize=7)
    else:
        no_data(ax, "No data for " + ", ".join(labels))
    return drawn


def tree_labels(exp, wanted):
    """Wanted labels with data; if none, every label with data (stand-ins, named in captions)."""
    have = [w for w in wanted if w in exp.labels()]
    return have if have else exp.labels()


def fig4_6(exps):
    exp = exps["step-size"]
    wanted = ["lrta", "nilrta"]
    labels = tree_labels(exp, wanted)
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.0))
    fig.suptitle("Fig. 4.6: path length vs step size")
    drawn = series_vs_step(axes[0], exp, labels, "length_rt", "path length (Rt)", outside=True)
    axes[0].set_title("(a) mean path length")
    d = exp.paired("nilrta", "lrta")
    if d:
        d.sort(key=lambda r: r["step"])
        axes[1].plot([r["step"] for r in d], [r["mean"] for r in d], "o-", label="mean")
        axes[1].plot([r["step"] for r in d], [r["m3s"] for r in d], "--", label="mean + 3 sigma")
        axes[1].legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2)
        axes[1].set_xlabel("step dpsi (rad)")
        axes[1].set_ylabel("NILRTA* - LRTA* length (Rt)")
    else:
        no_data(axes[1], "(b) needs paired runs of nilrta and lrta")
    axes[1].set_title("(b) NILRTA* - LRTA*")
    caption = ("Thesis Fig. 4.6: (a) mean path length and 99.7 % bound vs step for "
               f"{fmt_list(drawn) or 'no planner'}; (b) mean and mean + 3 sigma of the paired "
               "difference NILRTA* - LRTA* (thesis: mean rises 1.12 Rt over 0.177-0.706 rad, "
               "0.353 Rt over 0.177-0.412 rad)." + missing_note(exp.missing(wanted)) + " "
               + exp.describe(labels=drawn, rows=[r for l in drawn for r in exp.rows(label=l)]))
    fig.tight_layout()
    return fig, caption


def continuum_limit(exps, label):
    """touring's mean length on the continuum config's scenarios (the limit of the tree as the
    step goes to zero), the exact tree's at its step, and whether those scenarios are the ones
    `label` was fitted on in step-size: a dict, or None without touring data."""
    cont = exps.get("continuum")
    stats = {s["label"]: s for s in cont.stats()} if cont else {}
    if "touring" not in stats:
        return None
    fitted = {r["scenario_hash"] for r in exps["step-size"].rows(label=label)}
    runs = cont.rows(label="touring", usable=False)
    ran = {r["scenario_hash"] for r in runs}
    tree = stats.get("optimal")
    return {"mean": stats["touring"]["mean"], "runs": stats["touring"]["runs"],
            "unsensed": sum(1 for r in runs if not r["senses_all"]),
            "not_ok": stats["touring"]["not_ok"], "same": fitted == ran,
            "common": len(fitted & ran), "tree": tree, "describe": cont.describe()}


def fig4_7(exps):
    exp = exps["step-size"]
    label = preferred(exp, ["lrta"])
    fig, ax = plt.subplots(figsize=(6, 4.2))
    fits = [f for f in exp.fit() if f["label"] == label] if label else []
    if not fits:
        no_data(ax, "No fit: needs mean lengths at two or more steps in 0.177-0.412 rad")
        return fig, ("Thesis Fig. 4.7: fit f(x) = a x^2 + b. No data."
                     + missing_note(exp.missing(["lrta"])) + " " + exp.describe())
    f = fits[0]
    s = sorted([r for r in exp.stats() if r["label"] == label and r["step"] <= 0.4121],
               key=lambda r: r["step"])
    ax.plot([r["step"] for r in s], [r["mean"] for r in s], "o", label=f"{label} mean length")
    xs = np.linspace(0, max(r["step"] for r in s), 100)
    ax.plot(xs, f["a"] * xs ** 2 + f["b"], "-", label=f"{f['a']:.3f} x^2 + {f['b']:.3f}")
    ax.plot([0], [f["b"]], "D", color="C1", label=f"zero-step estimate b = {f['b']:.3f} Rt")
    limit = continuum_limit(exps, label)
    if limit:
        ax.axhline(limit["mean"], color="C2", ls="--", lw=1.2,
                   label=f"touring (continuum) {limit['mean']:.3f} Rt")
        if limit["tree"]:
            t = limit["tree"]
            ax.plot([t["step"]], [t["mean"]], "s", color="C3",
                    label=f"exact tree (optimal) at {t['step']:.3f} rad: {t['mean']:.3f} Rt")
    ax.set_xlabel("step dpsi (rad)")
    ax.set_ylabel("mean path length (Rt)")
    ax.set_title(f"Fig. 4.7: zero-step estimate {f['b']:.3f} Rt, gap {f['gap']:.2f} %"
                 + (f"; continuum {limit['mean']:.3f} Rt" if limit else ""), fontsize=10)
    ax.legend(fontsize=7)
    caption = (f"Thesis Fig. 4.7: least-squares f(x) = a x^2 + b (Ceres) of {label}'s mean length "
               f"over steps 0.177-0.412 rad: a = {f['a']:.4f}, b = {f['b']:.4f} Rt; the mean at "
               f"{f['min_step']:.3f} rad is {f['gap']:.2f} % above b (thesis: 1.8 % at 0.177 rad).")
    if limit:
        scen = ("the same scenarios" if limit["same"] else
                f"scenarios of which {limit['common']} are among those fitted")
        caption += (f" Dashed: the true limit, touring's mean length in the continuum of sensing "
                    f"configurations on {scen}, {limit['mean']:.4f} Rt over "
                    f"{limit['runs'] - limit['unsensed']} of {limit['runs']} runs ("
                    f"{limit['unsensed']} not sensing every target, left out; {limit['not_ok']} "
                    f"stopped by a limit or failed), against b = {f['b']:.4f} Rt "
                    f"(b - touring = {f['b'] - limit['mean']:+.4f} Rt).")
        if limit["tree"]:
            t = limit["tree"]
            caption += (f" Square: the exact tree search (optimal) at {t['step']:.3f} rad, "
                        f"{t['mean']:.4f} Rt over {t['runs']} runs.")
        caption += " Continuum: " + limit["describe"]
    else:
        caption += " No touring data (config continuum), so the true limit is not drawn."
    caption += (missing_note(exp.missing(["lrta"])) + " "
                + exp.describe(labels=[label], rows=exp.rows(label=label)))
    return fig, caption


def fig4_8(exps):
    exp = exps["step-size"]
    wanted = ["lrta", "nilrta"]
    labels = tree_labels(exp, wanted)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    drawn = series_vs_step(axes[0], exp, labels, "wall_s", "running time (s)")
    series_vs_step(axes[1], exp, labels, "time_to_best_s", "time to best path (s)", bound=False)
    for ax in axes:
        set_log_if_positive(ax)
    axes[0].set_title("(a) total running time")
    axes[1].set_title("(b) time at which the best path was found")
    caption = ("Thesis Fig. 4.8: mean running time with 99.7 % bound (a) and mean time to best "
               f"(b) vs step, {fmt_list(drawn) or 'no planner'} (thesis at 0.177 rad: LRTA* 18 s, "
               "NILRTA* 0.4 s)." + missing_note(exp.missing(wanted)) + " "
               + exp.describe(labels=drawn, rows=[r for l in drawn for r in exp.rows(label=l)]))
    return fig, caption


def fig4_9(exps):
    exp = exps["step-size"]
    wanted = ["lrta", "nilrta"]
    labels = tree_labels(exp, wanted)
    fig, ax = plt.subplots(figsize=(6, 4.2))
    drawn = []
    for i, label in enumerate(labels):
        by_depth = {}
        for r in exp.rows(label=label):
            rt = json.loads(r["path_json"])["turn_radius"]
            depth = int(round(r["length"] / (r["step_rad"] * rt)))  # steps along the path
            by_depth.setdefault(depth, []).append(r["wall_s"])
        if by_depth:
            d = sorted(by_depth)
            ax.plot(d, [np.mean(by_depth[k]) for k in d], "o-", ms=3, color=f"C{i}", label=label)
            drawn.append(label)
    ax.set_xlabel("tree depth (steps along the path)")
    ax.set_ylabel("mean running time (s)")
    if drawn:
        set_log_if_positive(ax)
        ax.legend(fontsize=8)
    else:
        no_data(ax, "No data.")
    ax.set_title("Fig. 4.9: running time vs tree depth")
    caption = ("Thesis Fig. 4.9: mean running time vs depth of the path tree (path length / step "
               f"length, all steps pooled), {fmt_list(drawn) or 'no planner'} (thesis: LRTA* "
               "under 0.5 s to depth ~20, NILRTA* to ~30)." + missing_note(exp.missing(wanted))
               + " " + exp.describe(labels=drawn, rows=[r for l in drawn for r in exp.rows(label=l)]))
    return fig, caption


def fig4_10(exps):
    exp = exps["run-limit"]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    pts = []
    for label in exp.labels():
        rows = exp.rows(label=label)
        limit = json.loads(rows[0]["options"]).get("run_limit") if rows else None
        if limit is None:
            continue
        pts.append((int(limit), label))
    pts.sort()
    if pts:
        t = {s["label"]: s for s in exp.stats("wall_s")}
        l = {s["label"]: s for s in exp.stats("length_rt")}
        x = [p[0] for p in pts]
        axes[0].semilogx(x, [t[p[1]]["mean"] for p in pts], "o-")
        axes[1].semilogx(x, [l[p[1]]["mean"] for p in pts], "o-")
        for ax, y in zip(axes, ["mean running time (s)", "mean path length (Rt)"]):
            ax.set_xlabel("run limit (trials without improvement)")
            ax.set_ylabel(y)
    else:
        for ax in axes:
            no_data(ax, "No data: nilrta has no runs.")
    axes[0].set_title("(a) running time")
    axes[1].set_title("(b) path length")
    caption = ("Thesis Fig. 4.10: NILRTA* running time (a) and path length (b) vs run limit at "
               "0.177 rad (thesis: 0.045 s at 1,000; length improves 0.265 Rt, 5.8 %, over the "
               "range)." + missing_note(exp.missing()) + " " + exp.describe())
    return fig, caption


def fig4_11(exps):
    exp = exps["step-size"]
    wanted = ["lrta", "nilrta-100"]
    labels = tree_labels(exp, wanted)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    drawn = series_vs_step(axes[0], exp, labels, "wall_s", "running time (s)")
    series_vs_step(axes[1], exp, labels, "length_rt", "path length (Rt)")
    set_log_if_positive(axes[0])
    axes[0].set_title("(a) running time")
    axes[1].set_title("(b) path length")
    caption = ("Thesis Fig. 4.11: NILRTA* with run limit 100 against LRTA* over steps, running "
               f"time (a) and length (b), {fmt_list(drawn) or 'no planner'} (thesis: lengths "
               "0.235 Rt above LRTA*)." + missing_note(exp.missing(wanted)) + " "
               + exp.describe(labels=drawn, rows=[r for l in drawn for r in exp.rows(label=l)]))
    return fig, caption


SIX = ["potential-single", "potential-multi", "branch-single", "branch-multi", "lrta", "nilrta"]


def bars(ax, exp, metric, ylabel, log=False):
    stats = {s["label"]: s for s in exp.stats(metric)}
    labels = [l for l in exp.labels() if l in stats]
    x = np.arange(len(labels))
    if not labels:
        no_data(ax, "No data.")
        return labels
    ax.bar(x, [stats[l]["mean"] for l in labels], color="C0", label="mean")
    ax.plot(x, [stats[l]["bound"] for l in labels], "v", color="C3", label="99.7 % bound")
    ax.set_xticks(x)
    ax.set_xticklabels(labels, rotation=20, fontsize=8)
    ax.set_ylabel(ylabel)
    if log:
        set_log_if_positive(ax)
    ax.legend(fontsize=8)
    return labels


def fig4_12(exps):
    exp = exps["comparison"]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    drawn = bars(ax, exp, "wall_s", "running time (s)", log=True)
    ax.set_title("Fig. 4.12: running time, step 0.177 rad")
    stats = {s["label"]: s for s in exp.stats("wall_s")}
    numbers = "; ".join(f"{l} mean {stats[l]['mean']:.4g} s, bound {stats[l]['bound']:.4g} s"
                        for l in drawn)
    caption = (f"Thesis Fig. 4.12: mean running time and 99.7 % bound of the {len(drawn)} "
               f"planners drawn at 0.177 rad ({numbers}; thesis: potential fields < 1 ms, LRTA* 17.5 s, NILRTA* "
               "0.39 s with bound 1.6 s)." + missing_note(exp.missing(SIX)) + " " + exp.describe())
    return fig, caption


def fig4_13(exps):
    exp = exps["comparison"]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    drawn = bars(ax, exp, "length_rt", "path length (Rt)")
    ax.set_title("Fig. 4.13: path length, step 0.177 rad")
    stats = {s["label"]: s for s in exp.stats("length_rt")}
    numbers = "; ".join(f"{l} mean {stats[l]['mean']:.3f} Rt" for l in drawn)
    caption = (f"Thesis Fig. 4.13: mean path length and 99.7 % bound of the {len(drawn)} "
               f"planners drawn at 0.177 rad ({numbers}; thesis: LRTA* 4.53, NILRTA* 4.66, potential-single 6.67, "
               "branch-single 5.34, branch-multi 5.00 Rt)." + missing_note(exp.missing(SIX))
               + " " + exp.describe())
    return fig, caption


def vs_targets(ax, exp, metric, ylabel, log=False):
    stats = exp.stats(metric)
    drawn = []
    # Each planner its own colour and marker; its bound the same colour, thin and dotted.
    markers = "osv^DPX*"
    for i, label in enumerate(exp.labels()):
        s = sorted([r for r in stats if r["label"] == label], key=lambda r: r["targets"])
        if not s:
            continue
        x = [r["targets"] for r in s]
        ax.plot(x, [r["mean"] for r in s], "-", marker=markers[i % len(markers)], color=f"C{i % 10}",
                label=f"{label} mean")
        ax.plot(x, [r["bound"] for r in s], ":", marker=markers[i % len(markers)], ms=3,
                color=f"C{i % 10}", lw=0.9, alpha=0.7)
        drawn.append(label)
    ax.set_xlabel("number of targets")
    ax.set_ylabel(ylabel)
    if drawn:
        if log:
            set_log_if_positive(ax)
        ax.legend(fontsize=7, title="dotted: 99.7 % bound", title_fontsize=7)
    else:
        no_data(ax, "No data.")
    return drawn


def fig4_14(exps):
    exp = exps["target-count"]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    vs_targets(ax, exp, "wall_s", "running time (s)", log=True)
    ax.set_title("Fig. 4.14: running time vs number of targets, step 0.235 rad")
    caption = ("Thesis Fig. 4.14: mean running time (solid) and 99.7 % bound (dotted) vs number "
               "of targets, 1-8, at 0.235 rad (thesis: LRTA* bound ~15 s and NILRTA* ~1.75 s at "
               "8 targets)." + missing_note(exp.missing(SIX)) + " " + exp.describe())
    return fig, caption


def fig4_15(exps):
    exp = exps["target-count"]
    fig, ax = plt.subplots(figsize=(7, 4.2))
    drawn = vs_targets(ax, exp, "length_rt", "path length (Rt)")
    ax.set_title("Fig. 4.15: path length vs number of targets, step 0.235 rad")
    caption = (f"Thesis Fig. 4.15: mean path length (solid) and 99.7 % bound (dotted) of the "
               f"{len(drawn)} planners drawn ({fmt_list(drawn)}), each its own colour and marker, "
               "vs number of targets, 1-8, at 0.235 rad." + missing_note(exp.missing(SIX)) + " "
               + exp.describe())
    return fig, caption


def fig4_16(exps):
    exp = exps["target-count"]
    label = preferred(exp, ["lrta"])
    fig, ax = plt.subplots(figsize=(6, 5.5))
    rows = exp.rows(label=label, targets=8) if label else []
    if not rows:
        no_data(ax, "No 8-target data.")
        return fig, ("Thesis Fig. 4.16: an 8-target path. No data." + missing_note(exp.missing(["lrta"]))
                     + " " + exp.describe())
    row = sorted(rows, key=lambda r: r["length_rt"])[len(rows) // 2]  # the median path
    scenario, _ = draw_plan(ax, row, label=label)
    draw_scenario(ax, scenario)
    ax.legend(fontsize=8)
    ax.set_title(f"Fig. 4.16: {label}, 8 targets, {row['length_rt']:.2f} Rt")
    caption = (f"Thesis Fig. 4.16: path for eight targets by {label} (thesis: LRTA*), the median-"
               f"length one of the set, scenario {row['scenario_id']}, step {row['step_rad']:.3f} "
               "rad." + missing_note(exp.missing(["lrta"])) + " "
               + exp.describe(labels=[label], rows=rows))
    return fig, caption


def validation_figure(exps, number, source, title):
    exp = exps["validation-" + source]
    fig, ax = plt.subplots(figsize=(6, 5.5))
    rows = exp.rows()
    by_label = {}
    for r in rows:
        by_label.setdefault(r["label"], {})[r["scenario_hash"]] = r
    wanted = ["lrta", "dubins-global"]
    if not rows:
        no_data(ax, "No data: needs runs of lrta and dubins-global.")
        return fig, (f"Thesis Fig. {number}: {title}. Not drawn." + missing_note(exp.missing(wanted))
                     + " " + exp.describe())
    first = rows[0]["scenario_hash"]
    for i, (label, rs) in enumerate(by_label.items()):
        if first in rs:
            scenario, _ = draw_plan(ax, rs[first], color=f"C{i}",
                                    label=f"{label} {rs[first]['length_rt']:.3f} Rt")
    draw_scenario(ax, scenario)
    ax.legend(fontsize=8)
    summary = ""
    paired = exp.paired("lrta", "dubins-global")  # `sensepath report --paired`
    means = {s["label"]: s["mean"] for s in exp.stats("length_rt")}
    if paired and means.get("dubins-global", 0) > 0:
        d = paired[0]
        shorter = 100 * (1 - means["lrta"] / means["dubins-global"])
        summary = (f" Over {d['n']} scenarios, LRTA* minus global search: mean "
                   f"{d['mean']:.3f} Rt (sigma {d['std']:.3f}); LRTA*'s mean length is "
                   f"{abs(shorter):.1f} % {'below' if shorter >= 0 else 'above'} the global "
                   "search's.")
    ax.set_title(f"Fig. {number}: {source} sensor")
    caption = (f"Thesis Fig. {number}: {title}.{summary}" + missing_note(exp.missing(wanted)) + " "
               + exp.describe(rows=rows))
    return fig, caption


# ---------------------------------------------------------------------------------------------
# Landscapes of the constrained-end parameterizations (Figs. 2.6 and 2.9), from
# `sensepath landscape`, which also measures how rugged a surface is.

def _landscape(sensepath, scenario, *args):
    """Runs `sensepath landscape` on a scenario dict; returns (csv rows, roughness dict, trace)."""
    with tempfile.TemporaryDirectory() as tmp:
        sc = os.path.join(tmp, "s.json")
        with open(sc, "w") as f:
            json.dump(scenario, f)
        out = os.path.join(tmp, "l.csv")
        cmd = [sensepath, "landscape", "--scenario", sc, "--out", out] + list(args)
        trace_path = None
        if "--trace-planner" in args:
            trace_path = os.path.join(tmp, "t.csv")
            cmd += ["--trace-out", trace_path]
        text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
        rows = list(csv.DictReader(open(out)))
        trace = list(csv.DictReader(open(trace_path))) if trace_path else []
    # "roughness: L lines, J jumps per line, total variation T Rt per line, largest jump X Rt"
    words = text.replace(",", "").split()
    rough = {"lines": int(words[1]), "jumps": float(words[3]), "tv": float(words[9]),
             "largest": float(words[15])}
    return rows, rough, trace


def _pair_scenarios(count, seed, close):
    """Two-target scenarios: a pair 0.3-0.6 Rt apart (close) or 4-6 Rt apart (far), thesis units."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        heading = float(rng.uniform(0, 2 * math.pi))
        centre = rng.uniform(1.0, 2.0, size=2) * 1700.0 * (1.0 if close else 3.0)
        sep = float(rng.uniform(0.3, 0.6) if close else rng.uniform(4.0, 6.0)) * 1700.0
        a = float(rng.uniform(0, 2 * math.pi))
        t0 = centre + 0.5 * sep * np.array([math.cos(a), math.sin(a)])
        t1 = centre - 0.5 * sep * np.array([math.cos(a), math.sin(a)])
        out.append({"vehicle": {"x": 0.0, "y": 0.0, "heading": heading},
                    "targets": [t0.tolist(), t1.tolist()]})
    return out


def fig2_6(exps):
    sensepath = exps["paths"].sensepath
    quick = exps["paths"].quick
    points = 180 if quick else 720
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    rng = np.random.default_rng(26)
    notes = []
    for k, ax in enumerate(axes):
        side = 2.35 * 1700.0
        sc = {"vehicle": {"x": float(rng.uniform(0, side)), "y": float(rng.uniform(0, side)),
                          "heading": float(rng.uniform(0, 2 * math.pi))},
              "targets": [rng.uniform(0, side, size=2).tolist() for _ in range(3)]}
        rows, rough, trace = _landscape(sensepath, sc, "--param", "dubins-reduced", "--dims", "0",
                                        "--points", str(points), "--order", "0,1,2",
                                        "--trace-planner", "dubins-reduced")
        x = [math.degrees(float(r["x0"])) for r in rows]
        y = [float(r["length"]) / 1700.0 for r in rows]
        ax.plot(x, y, lw=1, label="path length")
        tx = [math.degrees(float(t["x0"])) % 360 for t in trace]
        ty = [float(t["length"]) / 1700.0 for t in trace]
        ax.plot(tx, ty, "r.", ms=3, label="bracketing evaluations")
        best = min(range(len(y)), key=lambda i: y[i])
        ax.plot([x[best]], [y[best]], "k*", ms=10, label="grid minimum")
        ax.set_xlabel("heading into the first target (deg)")
        ax.set_ylabel("path length (Rt)")
        ax.set_title(f"({'ab'[k]}) order 0,1,2: {rough['jumps']:.0f} jumps")
        ax.legend(fontsize=7)
        found = min(ty) if ty else float("nan")
        notes.append(f"({'ab'[k]}) grid minimum {y[best]:.3f} Rt, bracketing search found "
                     f"{found:.3f} Rt with {len(trace)} evaluations, {rough['jumps']:.0f} jumps, "
                     f"total variation {rough['tv']:.1f} Rt")
    caption = ("Thesis Fig. 2.6: path length vs heading into the first target for two seeded "
               "three-target problems (reduced-variable Dubins strings, §2.2.3, order 0,1,2, "
               f"{points} grid points), with the points the bracketing search (dubins-reduced) "
               "evaluated. " + "; ".join(notes) + ". Ran `sensepath landscape --param "
               "dubins-reduced --trace-planner dubins-reduced`.")
    return fig, caption


def fig2_9(exps):
    sensepath = exps["paths"].sensepath
    quick = exps["paths"].quick
    points = 60 if quick else 180
    count = 3 if quick else 30
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    stats = {}
    for close in (False, True):
        for param in ("dubins", "linkage"):
            jumps, tvs = [], []
            for k, sc in enumerate(_pair_scenarios(count, 29 if close else 92, close)):
                dims = "0,1" if param == "linkage" else "0"
                rows, rough, _ = _landscape(sensepath, sc, "--param", param, "--dims", dims,
                                            "--points", str(points))
                jumps.append(rough["jumps"])
                tvs.append(rough["tv"])
                if param == "linkage" and k == 0:
                    ax = axes[1 if close else 0]
                    rt = sc["vehicle"].get("turn_radius", 1700.0)
                    z = np.array([float(r["length"]) / rt for r in rows]).reshape(points, points)
                    im = ax.imshow(z, origin="lower", extent=[0, 360, 0, 360], aspect="auto",
                                   cmap="viridis")
                    fig.colorbar(im, ax=ax, label="path length (Rt)")
                    ax.set_xlabel("phi1, segment one (deg)")
                    ax.set_ylabel("phi1, segment two (deg)")
                    ax.set_title(f"({'ba'[not close]}) {'close' if close else 'far'} pair: "
                                 f"{rough['jumps']:.1f} jumps per line")
            stats[(close, param)] = (float(np.mean(jumps)), float(np.mean(tvs)))
    ax = axes[2]
    labels = ["dubins far", "dubins close", "linkage far", "linkage close"]
    keys = [(False, "dubins"), (True, "dubins"), (False, "linkage"), (True, "linkage")]
    bars = ax.bar(labels, [stats[k][0] for k in keys],
                  color=["#9ecae1", "#3182bd", "#fdae6b", "#e6550d"])
    # The value on every bar, so a bar of height zero reads as zero, not as missing.
    ax.bar_label(bars, fmt="%.2f", fontsize=8)
    ax.margins(y=0.15)
    ax.set_ylabel("mean jumps per grid line")
    ax.set_title(f"(c) roughness over {count} seeded pairs each")
    ax.tick_params(axis="x", labelsize=8)
    nums = "; ".join(f"{l}: {stats[k][0]:.2f} jumps per line, total variation {stats[k][1]:.1f} Rt"
                     for l, k in zip(labels, keys))
    caption = ("Thesis Fig. 2.9: path-length surfaces of two-target linkage tours over the phi1 "
               "of both segments (§2.3), (a) targets 4-6 Rt apart, (b) 0.3-0.6 Rt apart, "
               f"{points} x {points} grid; (c) roughness over {count} seeded pairs of each kind, "
               "for the heading (dubins, 1-D) and linkage (2-D) parameterizations. A jump is a "
               "step between grid neighbours steeper than 10 Rt per radian. " + nums +
               ". Ran `sensepath landscape`.")
    return fig, caption



# ---------------------------------------------------------------------------------------------
# Beyond the thesis: the certified lower bound of every scenario (config gaps.yaml).

def gaps_progress(exps):
    """Lower and upper bound against time, one colour per scenario, from the table progress."""
    exp = exps["gaps"]
    fig, ax = plt.subplots(figsize=(7, 4.4))
    bounds = exp.table("--bounds")
    points = {}
    for p in exp.table("--progress"):
        points.setdefault(p["bound_key"], []).append(p)
    if not bounds:
        no_data(ax, "No bounds: the config asks for none, or none were computed.")
        return fig, "Lower and upper bounds against time: no bounds stored. " + exp.describe()
    gaps = []
    for i, b in enumerate(bounds):
        rt = b["lower_bound"] / b["lower_bound_rt"] if b["lower_bound_rt"] else 1.0
        pts = sorted(points.get(b["bound_key"], []), key=lambda p: p["time_s"])
        # The bound holds from each point to the next; its last value until the bound stopped.
        t = [p["time_s"] for p in pts] + [max(b["wall_s"], pts[-1]["time_s"] if pts else 0.0)]
        lb = [p["lower_bound"] / rt for p in pts] + [b["lower_bound"] / rt]
        color = f"C{i % 10}"
        ax.step(t, lb, where="post", color=color, lw=1.2)
        if b["upper_bound"] is not None:  # JSON null: no run on the scenario gave a path
            ax.hlines(b["upper_bound"] / rt, t[0], t[-1], colors=color, linestyles="--", lw=0.9)
            gaps.append(b["upper_bound"] / b["lower_bound"] - 1 if b["lower_bound"] > 0 else 0.0)
    ax.set_xscale("log")
    ax.set_xlabel("bound's running time (s)")
    ax.set_ylabel("path length (Rt)")
    ax.plot([], [], "k-", label="lower bound")
    ax.plot([], [], "k--", label="best run (upper bound)")
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("Certified lower bound against time, and the best run")
    statuses = {}
    for b in bounds:
        statuses[b["status"]] = statuses.get(b["status"], 0) + 1
    limit = exp.meta["bound"]["time_limit_s"] if exp.meta.get("bound") else 0
    caption = (f"Lower bound (solid, from the table progress: one point per refinement round that "
               f"raised it) and the shortest run of any planner on the scenario (dashed, the upper "
               f"bound the refinement ran against) for {len(bounds)} scenarios, "
               f"{limit:g} s per bound ("
               + ", ".join(f"{n} {s}" for s, n in sorted(statuses.items()))
               + "). Gap of the best run to the bound: "
               + (f"median {np.median(gaps):.3f}, max {max(gaps):.3f}" if gaps else "none")
               + ". No flyable path that senses every target is shorter than the solid line. "
               + exp.describe())
    return fig, caption


def all_figures(exps, ctx):
    """ctx: {"bin": sensepath executable, "data": folder for derived data, "quick": bool}."""
    p = exps["paths"]
    return {
        "fig2_6": lambda: fig2_6(exps),
        "fig2_9": lambda: fig2_9(exps),
        "fig3_11": lambda: path_figure(p, "3.11", "potential-single", "single-source potential field path"),
        "fig3_13": lambda: path_figure(p, "3.13", "potential-multi", "multi-source potential field path"),
        "fig3_14": lambda: path_figure(p, "3.14", "branch-single", "single-source potential field with branching"),
        "fig3_15": lambda: path_figure(p, "3.15", "branch-multi", "multi-source potential field with branching"),
        "fig3_16": lambda: path_figure(p, "3.16", "lrta", "LRTA* path", pick=0),
        "fig3_17": lambda: path_figure(p, "3.17", "lrta", "LRTA* path", pick=1),
        "fig3_19": lambda: path_figure(p, "3.19", "lrta", "LRTA* path", pick=2),
        "fig3_20": lambda: path_figure(p, "3.20", "nilrta", "NILRTA* path"),
        "fig4_1": lambda: fig4_1(exps),
        "fig4_2": lambda: fig4_2(exps),
        "fig4_3": lambda: fig4_3(exps),
        "fig4_4": lambda: validation_figure(exps, "4.4", "narrow", "LRTA* with the footprint narrowed to 0.21 x 0.029 Rt against the constrained-end global search (thesis: 0.049 Rt apart)"),
        "fig4_5": lambda: validation_figure(exps, "4.5", "full", "LRTA* with the full footprint against the constrained-end global search (thesis: 33 % shorter)"),
        "fig4_6": lambda: fig4_6(exps),
        "fig4_7": lambda: fig4_7(exps),
        "fig4_8": lambda: fig4_8(exps),
        "fig4_9": lambda: fig4_9(exps),
        "fig4_10": lambda: fig4_10(exps),
        "fig4_11": lambda: fig4_11(exps),
        "fig4_12": lambda: fig4_12(exps),
        "fig4_13": lambda: fig4_13(exps),
        "fig4_14": lambda: fig4_14(exps),
        "fig4_15": lambda: fig4_15(exps),
        "fig4_16": lambda: fig4_16(exps),
        "gaps_progress": lambda: gaps_progress(exps),
    }
