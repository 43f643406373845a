"""Top-down preview of a world: obstacles, corridor walls, start, goal and the reference path."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from p3at_mj.worlds.geometry import world_outline
from p3at_mj.worlds.world import World


def draw_world(ax: Any, world: World) -> None:
    """Draw a world seen from above onto matplotlib axes (equal aspect, the arena's extent).

    Args:
        ax: A matplotlib ``Axes``.
        world: The world: its arena, obstacles (walls darker), A* reference path, start pose and
            goal.
    """
    from matplotlib.patches import Polygon, Rectangle

    xmin, ymin, xmax, ymax = world.arena
    ax.add_patch(Rectangle((xmin, ymin), xmax - xmin, ymax - ymin, fill=False, lw=3, ec="#555555"))
    for obstacle in world.obstacles:
        colour = "#666677" if obstacle.role == "wall" else "#a0826d"
        ax.add_patch(Polygon(world_outline(obstacle), closed=True, fc=colour, ec="black", lw=0.5))
    if world.reference_path:
        xs, ys = zip(*world.reference_path, strict=True)
        ax.plot(xs, ys, "-", color="#1f77b4", lw=1.5, label=f"A* {world.reference_length:.2f} m")
    sx, sy, yaw = world.start
    ax.plot([sx], [sy], "o", color="#2ca02c", ms=8, label="start")
    ax.arrow(sx, sy, 0.8 * math.cos(yaw), 0.8 * math.sin(yaw), width=0.08, color="#2ca02c")
    ax.plot([world.goal[0]], [world.goal[1]], "*", color="#d62728", ms=14, label="goal")
    ax.set_xlim(xmin - 0.5, xmax + 0.5)
    ax.set_ylim(ymin - 0.5, ymax + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def save_preview(world: World, path: str | Path, dpi: int = 80) -> Path:
    """Draw a world seen from above into a PNG file.

    Args:
        world: The world.
        path: The PNG file to write.
        dpi: Resolution (the figure is 6 x 6 inches).

    Returns:
        The path written.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6, 6), dpi=dpi)
    ax = fig.add_subplot(1, 1, 1)
    draw_world(ax, world)
    ax.set_title(f"{world.id} ({world.config.difficulty}, seed {world.seed})")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    out = Path(path)
    fig.savefig(out)
    return out
