"""The benchmark's figures: a headless matplotlib figure, the method colours, the report's plots.

:func:`curve_figure` draws Figures 5 and 6 (a curve per training episode, mean and 95% bootstrap
band over seeds), :func:`paths_figure` Figure 7 (the greedy paths in the paper world over its map,
panels from :func:`path_panels`), :func:`suites_figure` the success rate per suite. The statistics
section draws its own two (:mod:`p3at_mj_train.bench.statistics.section`) with :func:`figure`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from p3at_mj.files import atomic_write
from p3at_mj.worlds.geometry import world_outline
from p3at_mj_train.bench.statistics.curves import STABLE_WINDOW, curve_band, moving_average

COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2")
"""One colour per method, in the order the methods are listed."""


def figure(width: float = 7.0, height: float = 4.0) -> Any:
    """A matplotlib ``Figure`` of the given size (inches) at 100 dpi, without a display."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), dpi=100)


def save_figure(fig: Any, path: Path) -> None:
    """Write ``fig`` to ``path`` atomically, in the format its suffix names.

    Raises:
        WriteError: The file could not be written (a full disk); ``path`` is as it was.
    """
    fmt = path.suffix.lstrip(".")
    atomic_write(path, lambda tmp: fig.savefig(tmp, format=fmt), f"the report's figure {path.name}")


SMOOTH_WINDOW = STABLE_WINDOW
"""Episodes in the moving average of the plotted curves."""


def curve_figure(
    path: Path,
    curves: dict[str, list[NDArray[np.float64]]],
    stable: dict[str, float | None],
    ylabel: str,
    title: str,
    rng: np.random.Generator,
) -> None:
    """Figures 5 and 6: each method's curves smoothed, mean and 95% band over seeds.

    Args:
        path: The PNG to write.
        curves: Method -> one curve per seed (per training episode).
        stable: Method -> the stable episode to mark (dashed), or None.
        ylabel: The y axis.
        title: The figure's title.
        rng: Source of the bands' bootstrap.
    """
    fig = figure()
    ax = fig.add_subplot(1, 1, 1)
    drawn = False
    for i, (label, runs) in enumerate(curves.items()):
        smooth = [moving_average(c, SMOOTH_WINDOW) for c in runs if len(c)]
        if not smooth:
            continue
        mean, lo, hi = curve_band(smooth, rng)
        x = np.arange(len(mean))
        colour = COLOURS[i % len(COLOURS)]
        ax.plot(x, mean, color=colour, lw=1.5, label=f"{label} ({len(smooth)} seeds)")
        ax.fill_between(x, lo, hi, color=colour, alpha=0.2, lw=0)
        at = stable.get(label)
        if at is not None and math.isfinite(at):
            ax.axvline(at, color=colour, ls="--", lw=1)
        drawn = True
    if not drawn:
        ax.text(0.5, 0.5, "no finished runs", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("training episode")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    if drawn:
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    save_figure(fig, path)


def paths_figure(path: Path, world: Any, panels: list[dict[str, Any]]) -> None:
    """Figure 7: one panel per method, its paths over the world's map (the best one bold).

    Args:
        path: The PNG to write.
        world: The paper world (None: the panels without a map).
        panels: :func:`path_panels`.
    """
    from matplotlib.patches import Polygon, Rectangle

    n = max(len(panels), 1)
    fig = figure(4.2 * n, 5.0)
    for i in range(n):
        ax = fig.add_subplot(1, n, i + 1)
        if world is not None:
            xmin, ymin, xmax, ymax = world.arena
            ax.add_patch(
                Rectangle((xmin, ymin), xmax - xmin, ymax - ymin, fill=False, lw=2, ec="#555555")
            )
            for obstacle in world.obstacles:
                colour = "#666677" if obstacle.role == "wall" else "#a0826d"
                ax.add_patch(Polygon(world_outline(obstacle), closed=True, fc=colour, lw=0))
            if world.reference_path:
                xs, ys = zip(*world.reference_path, strict=True)
                ax.plot(xs, ys, ":", color="black", lw=1.2, label="A*")
            ax.plot([world.start[0]], [world.start[1]], "o", color="#2ca02c", ms=7)
            ax.plot([world.goal[0]], [world.goal[1]], "*", color="#d62728", ms=12)
            ax.set_xlim(xmin - 0.5, xmax + 0.5)
            ax.set_ylim(ymin - 0.5, ymax + 0.5)
        if i >= len(panels):
            ax.set_title("no finished runs", fontsize=9)
            continue
        panel = panels[i]
        colour = COLOURS[i % len(COLOURS)]
        for run in panel["runs"]:
            xy = np.asarray(run["path"], dtype=np.float64).reshape(-1, 2)
            if not len(xy):
                continue
            best = run["best"]
            ax.plot(
                xy[:, 0],
                xy[:, 1],
                "-",
                color=colour,
                lw=2.0 if best else 0.8,
                alpha=1.0 if best else 0.35,
            )
            if run["outcome"] == "collision":
                ax.plot([xy[-1, 0]], [xy[-1, 1]], "x", color=colour, ms=7 if best else 4)
        ax.set_title(panel["title"], fontsize=8)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    save_figure(fig, path)


def suites_figure(
    path: Path, numbers: dict[str, Any], apf: dict[str, Any] | None, suites: Sequence[str]
) -> None:
    """The success rate per suite: each preset's IQM over seeds with its interval, the APF's.

    Args:
        path: The PNG to write.
        numbers: Preset -> its scores (:func:`p3at_mj_train.bench.report.scores.preset_numbers`).
        apf: The APF planner's numbers, or None.
        suites: Suite keys.
    """
    fig = figure(max(5.0, 1.8 * len(suites) + 2), 3.6)
    ax = fig.add_subplot(1, 1, 1)
    methods = list(numbers) + (["apf"] if apf else [])
    width = 0.8 / max(len(methods), 1)
    x = np.arange(len(suites))
    for i, label in enumerate(methods):
        values: list[float] = []
        errs: list[list[float]] = [[], []]
        for key in suites:
            if label == "apf":
                v = (apf or {})["suites"][key]["success_rate"]
                lo = hi = v
            else:
                s = numbers[label]["suites"][key]["success_rate"]
                v = s["iqm"]
                lo, hi = s["ci95"] if s["ci95"] else (v, v)
            v = float("nan") if v is None else v
            values.append(v)
            errs[0].append(0.0 if lo is None or not math.isfinite(v) else v - lo)
            errs[1].append(0.0 if hi is None or not math.isfinite(v) else hi - v)
        colour = "#7f7f7f" if label == "apf" else COLOURS[i % len(COLOURS)]
        ax.bar(
            x + (i - (len(methods) - 1) / 2) * width,
            values,
            width,
            yerr=errs,
            capsize=3,
            color=colour,
            label=label,
        )
    ax.set_xticks(x, list(suites))
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate (IQM over seeds)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    save_figure(fig, path)


def path_panels(
    labels: list[str],
    jobs: dict[str, list[dict[str, Any]]],
    numbers: dict[str, Any],
    apf_job: dict[str, Any] | None,
) -> list[dict[str, Any]]:
    """Figure 7's panels: each preset's paths (its best seed bold), then the APF planner's."""
    panels = []
    for label in labels:
        best = numbers[label]["best_seed"]
        runs_ = [
            {
                "path": j["paper"]["path"],
                "outcome": j["paper"]["episode"]["outcome"],
                "best": j["job"]["seed"] == best,
            }
            for j in jobs[label]
            if j["paper"]
        ]
        if not runs_:
            continue
        ep = next(j["paper"]["episode"] for j in jobs[label] if j["job"]["seed"] == best)
        panels.append(
            {
                "runs": runs_,
                "title": f"{label}: seed {best} {ep['outcome']}, {ep['path_length']:.2f} m, "
                f"{ep['turning_points']} turns\n({numbers[label]['paper_world']['successes']}/"
                f"{len(runs_)} seeds reach the goal)",
            }
        )
    if apf_job and apf_job["paper"]:
        ep = apf_job["paper"]["episode"]
        panels.append(
            {
                "runs": [
                    {"path": apf_job["paper"]["path"], "outcome": ep["outcome"], "best": True}
                ],
                "title": f"APF: {ep['outcome']}, {ep['path_length']:.2f} m, "
                f"{ep['turning_points']} turns",
            }
        )
    return panels


__all__ = [
    "COLOURS",
    "SMOOTH_WINDOW",
    "curve_figure",
    "figure",
    "path_panels",
    "paths_figure",
    "suites_figure",
]
