"""The robustness sweep: a policy's success and SPL as the robot meets what the model leaves out.

``p3at eval TARGET --suite S --perturb`` evaluates a run, a checkpoint, a planner, a user's
policy or an SB3 model over :data:`GRID`: the nominal env, then one knob at a time away from it:
range noise and dropout, one or two control periods of latency (the env's own knobs), lidar mount
yaw, floor friction, robot mass and motor gain (a :class:`p3at_mj.perturb.Perturbation`, applied
to the compiled model at each reset). Every cell drives the same episodes (world ``i`` with reset
seed ``seed + i``), so cells differ by the perturbation alone, and the env's compiled worlds are
its own (a perturbed model is never shared). Range noise, dropout and latency act on the
observation, as :class:`~p3at_mj.env.NavEnv` applies them: a planner that reads the env's rays
themselves (``apf``, ``dwa``, ``map``) does not meet them; the physical knobs reach every policy.
It writes ``robustness.json`` (each cell's success,
SPL, collision and timeout rates with 95% bootstrap intervals, and each episode's world, success
and SPL, from which a benchmark's report pools the sweeps of a method's seeds), ``robustness.md``
(the table) and ``robustness.png`` (success and SPL against each knob, one panel per knob).

:func:`robustness_score` is a sweep's one number, the robustness score that the benchmark report
and the leaderboard show: the mean success over the perturbed cells.
"""

from __future__ import annotations

import dataclasses
import json
import logging
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from p3at_mj.errors import InputError
from p3at_mj.files import atomic_write
from p3at_mj.perturb import Perturbation
from p3at_mj.scene import ModelCache
from p3at_mj.worlds.world import World
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import nav_of
from p3at_mj_train.evaluate import (
    Episode,
    Target,
    evaluate,
    load_target,
    summarize,
)
from p3at_mj_train.policy import is_policy_target, policy_loader
from p3at_mj_train.provenance import provenance
from p3at_mj_train.suites import suite_worlds

log = logging.getLogger(__name__)

ROBUSTNESS_FILE = "robustness.json"
"""A sweep's file: beside a run's results, in a benchmark job's directory and its ``results/``."""

SENSOR_KNOBS: tuple[str, ...] = ("range_noise", "range_dropout", "latency_steps")
"""Knobs that are :class:`~p3at_mj.env.NavEnv` attributes (the rest are Perturbation fields)."""


@dataclass(frozen=True)
class Knob:
    """One axis of the grid.

    Attributes:
        name: The env attribute or :class:`~p3at_mj.perturb.Perturbation` field it sets.
        label: Its name with its unit, for the table and the plot.
        nominal: Its value in the unperturbed env.
        values: The values the sweep tries, the nominal one aside.
    """

    name: str
    label: str
    nominal: float
    values: tuple[float, ...]


GRID: tuple[Knob, ...] = (
    Knob("range_noise", "range noise (m)", 0.0, (0.02, 0.05)),
    Knob("range_dropout", "range dropout", 0.0, (0.05, 0.1)),
    Knob("latency_steps", "latency (control periods)", 0, (1, 2)),
    Knob("mount_yaw_deg", "lidar mount yaw (deg)", 0.0, (-5.0, -2.0, 2.0, 5.0)),
    Knob("friction_scale", "friction (x)", 1.0, (0.6, 0.8, 1.2, 1.4)),
    Knob("mass_scale", "mass (x)", 1.0, (0.75, 1.25)),
    Knob("motor_gain_scale", "motor gain (x)", 1.0, (0.8, 1.2)),
)
"""What the real robot meets: sensor noise, delay, a turned mount, the floor, a load, the motors."""


def robustness_score(sweep: dict[str, Any]) -> float | None:
    """A sweep's robustness score: the mean success rate over its perturbed cells.

    Every perturbed cell counts once, whatever its knob (a knob with four values weighs twice one
    with two); the nominal cell is left out, so the score is the success a policy keeps when the
    robot meets one of the grid's perturbations, and a policy that fails nominally scores low too.

    Args:
        sweep: What ``robustness.json`` holds (its ``rows``).

    Returns:
        The score in [0, 1], or None when the sweep has no perturbed cell.
    """
    rows = sweep.get("rows") or []
    perturbed = [float(r["success_rate"]["mean"]) for r in rows if r.get("knob") != "nominal"]
    return sum(perturbed) / len(perturbed) if perturbed else None


def cells(grid: Sequence[Knob] = GRID) -> list[tuple[str, float]]:
    """The grid's cells in order: ``("nominal", 0)``, then each knob's values."""
    return [("nominal", 0.0)] + [(k.name, v) for k in grid for v in k.values]


def configure(target: Target, knob: str, value: float) -> None:
    """Set the env of ``target`` to the nominal env with one knob at ``value``."""
    nav = nav_of(target.env)
    nav.range_noise, nav.range_dropout, nav.latency_steps = 0.0, 0.0, 0
    nav.perturbation = Perturbation()
    if knob in SENSOR_KNOBS:
        setattr(nav, knob, int(value) if knob == "latency_steps" else float(value))
    elif knob != "nominal":
        nav.perturbation = dataclasses.replace(Perturbation(), **{knob: float(value)})


def sweep_output(metrics: Path, out: str | None, force: bool) -> Path:
    """Where the sweep writes ``robustness.json`` (``.md`` and ``.png`` beside it).

    Args:
        metrics: Where ``p3at eval`` would write the target's metrics.
        out: ``--out``: the JSON file, or None for ``<metrics folder>-perturb/robustness.json``.
        force: Replace an earlier sweep.

    Raises:
        InputError: An earlier sweep is there and ``force`` is off.
    """
    path = Path(out) if out else metrics.parent.with_name(metrics.parent.name + "-perturb")
    path = path if out else path / ROBUSTNESS_FILE
    if path.exists() and not force:
        raise InputError(
            f"{path} holds an earlier sweep; pass --force to replace it, or --out FILE"
        )
    return path


def _loader(
    target: str, apf_config: TrainConfig | None, env_id: str | None
) -> Callable[[list[World]], Target]:
    models = ModelCache()  # a perturbed model must not reach another env of the process
    if is_policy_target(target):
        return policy_loader(target, env_id, models)
    return lambda worlds: load_target(target, worlds, apf_config, models)


def run_sweep(
    target: str,
    suite: str,
    out: Path,
    episodes: int | None = None,
    seed: int = 0,
    apf_config: TrainConfig | None = None,
    env_id: str | None = None,
    grid: Sequence[Knob] = GRID,
    load: Callable[[list[World]], Target] | None = None,
) -> dict[str, Any]:
    """Evaluate ``target`` on ``suite`` in every cell of :data:`GRID`; write the table and plot.

    Args:
        target: Whatever ``p3at eval`` takes: a run, a checkpoint, a planner, a user's policy.
        suite: The suite directory or shipped suite name.
        out: The JSON file (see :func:`sweep_output`); the ``.md`` and ``.png`` go beside it.
        episodes: Episodes per cell (default: one per world).
        seed: Reset seed of the first episode and of the bootstrap.
        apf_config: For a planner: the configuration whose env it drives in.
        env_id: For a user's policy or an SB3 model: its env.
        grid: The knobs and their values.
        load: Loads the target on the suite's worlds instead (a benchmark's method job: its
            trained policy); it must give the env a model cache of its own.

    Returns:
        What ``robustness.json`` holds.
    """
    worlds, n = suite_worlds(suite, episodes)
    loaded = (load or _loader(target, apf_config, env_id))(worlds)
    rows = []
    try:
        for knob, value in cells(grid):
            configure(loaded, knob, value)
            results = evaluate(loaded.env, loaded.policy, worlds, n, seed)
            assert results is not None  # no stop
            agg = summarize(results, seed)["aggregate"]
            rows.append(
                {"knob": knob, "value": value}
                | {k: agg[k] for k in _METRICS}
                | {"episodes": _episodes(results)}
            )
            log.info(
                "%s = %g: success %.1f%%, SPL %.3f",
                knob,
                value,
                100 * agg["success_rate"]["mean"],
                agg["spl"]["mean"],
            )
    finally:
        loaded.env.close()
    sweep = {
        "policy": loaded.source,
        "suite": suite,
        "episodes": n,
        "seed": seed,
        "config": loaded.config,
        "grid": [dataclasses.asdict(k) for k in grid],
        "rows": rows,
        "provenance": provenance(),
    }
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(out, lambda tmp: tmp.write_text(json.dumps(sweep, indent=2) + "\n"))
    markdown = sweep_markdown(sweep)
    atomic_write(out.with_suffix(".md"), lambda tmp: tmp.write_text(markdown))
    plot_sweep(sweep, out.with_suffix(".png"))
    log.info("robustness of %s on %s -> %s", loaded.source, suite, out)
    return sweep


PLOT_COLUMNS = 4
"""Panels per row of the plot."""

_METRICS: tuple[str, ...] = ("success_rate", "spl", "collision_rate", "timeout_rate")


def _episodes(results: Sequence[Episode]) -> dict[str, list[Any]]:
    """Each episode's world, success and SPL, in order (what a report pools over seeds)."""
    return {
        "world_id": [str(e.world_id) for e in results],
        "success": [int(e.outcome == "success") for e in results],
        "spl": [round(float(e.spl), 6) for e in results],
    }


def _cell(stat: dict[str, Any], percent: bool) -> str:
    scale, fmt = (100.0, "{:.1f}") if percent else (1.0, "{:.3f}")
    low, high = stat["ci95"]
    mean, low, high = (fmt.format(scale * x) for x in (stat["mean"], low, high))
    return f"{mean} [{low}, {high}]"


def sweep_markdown(sweep: dict[str, Any]) -> str:
    """The sweep as a markdown table: one row per cell, each rate with its 95% interval."""
    labels = {k["name"]: k["label"] for k in sweep["grid"]} | {"nominal": "nominal"}
    lines = [
        f"# Robustness of {sweep['policy']} on {sweep['suite']}",
        "",
        f"{sweep['episodes']} episodes per cell (world i, reset seed {sweep['seed']} + i, the "
        "same in every cell); 95% bootstrap intervals. Range noise, dropout and latency act on "
        "the observation (a planner that reads the env's rays does not meet them).",
        "",
        "| perturbation | value | success % | SPL | collision % | timeout % |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for row in sweep["rows"]:
        value = "" if row["knob"] == "nominal" else f"{row['value']:g}"
        lines.append(
            f"| {labels[row['knob']]} | {value} | {_cell(row['success_rate'], True)} | "
            f"{_cell(row['spl'], False)} | {_cell(row['collision_rate'], True)} | "
            f"{_cell(row['timeout_rate'], True)} |"
        )
    return "\n".join(lines) + "\n"


def _first(point: tuple[float, Any]) -> float:
    return point[0]


def plot_sweep(sweep: dict[str, Any], path: Path) -> None:
    """Success and SPL against each knob, with 95% intervals, one panel per knob (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    nominal = sweep["rows"][0]
    knobs = sweep["grid"]
    columns = min(len(knobs), PLOT_COLUMNS)
    rows_of_panels = -(-len(knobs) // columns)
    fig, grid = plt.subplots(
        rows_of_panels,
        columns,
        figsize=(3.2 * columns, 2.9 * rows_of_panels),
        sharey=True,
        squeeze=False,
    )
    axes = list(grid.ravel())
    for ax in axes[len(knobs) :]:
        ax.set_visible(False)
    for ax, knob in zip(axes, knobs, strict=False):
        rows = [r for r in sweep["rows"] if r["knob"] == knob["name"]]
        points = sorted([(knob["nominal"], nominal)] + [(r["value"], r) for r in rows], key=_first)
        xs = [x for x, _ in points]
        for key, name, marker in (("success_rate", "success", "o"), ("spl", "SPL", "s")):
            means = [r[key]["mean"] for _, r in points]
            errors = [
                [m - r[key]["ci95"][0] for m, (_, r) in zip(means, points, strict=True)],
                [r[key]["ci95"][1] - m for m, (_, r) in zip(means, points, strict=True)],
            ]
            ax.errorbar(xs, means, yerr=errors, marker=marker, capsize=3, label=name)
        ax.axvline(knob["nominal"], color="0.8", linewidth=0.8, zorder=0)
        ax.set_xlabel(knob["label"])
        ax.set_ylim(-0.02, 1.02)
    for ax in grid[:, 0]:
        ax.set_ylabel("rate")
    axes[0].legend(loc="lower left", fontsize="small")
    fig.suptitle(f"{sweep['policy']} on {sweep['suite']}", fontsize="medium")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
