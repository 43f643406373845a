"""Render the README's pictures: the robot in the ``paper`` world from the chase and top cameras.

Usage: .venv/bin/python docs/render_images.py  (writes docs/images/*.png; EGL, no display)
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from p3at_mj.apf import ApfPlanner
from p3at_mj.env import NavEnv

OUT = Path(__file__).resolve().parent / "images"


def main() -> None:
    """Drive the APF planner a few seconds into the paper world and save two views."""
    OUT.mkdir(exist_ok=True)
    frames = {}
    for camera, size in (("chase", (360, 640)), ("topdown", (640, 640))):
        env = NavEnv(world="paper", render_mode="rgb_array", render_camera=camera, render_size=size)
        planner = ApfPlanner(env.ray_angles)
        env.reset(seed=0)
        for _ in range(40):
            _, _, terminated, _, _ = env.step(planner.act(env))
            if terminated:
                break
        frames[camera] = env.render()
        env.close()
    for camera, frame in frames.items():
        plt.imsave(OUT / f"{camera}.png", frame)


if __name__ == "__main__":
    main()
