"""Trajectory metrics: length, turning points, SPL and smoothness of a driven path.

All functions take a driven path as an ``(N, 2)`` array of ``(x, y)`` positions in metres.

Turning points follow the paper's Table 2 in spirit: a turning point is a place where the heading of
the path changes by more than ``angle_threshold`` between two straight stretches. Sensor-level
jitter (the robot's own sway within one control step) is removed first by resampling the path at
a fixed arc-length spacing, so the count does not depend on the control period.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

DEFAULT_SPACING = 0.25
"""Arc-length spacing (m) at which paths are resampled before headings are compared."""

DEFAULT_TURN_THRESHOLD = math.radians(20.0)
"""Heading change (rad) above which a bend counts as a turning point."""


def _as_path(path: ArrayLike) -> NDArray[np.float64]:
    xy = np.asarray(path, dtype=np.float64)
    if xy.ndim != 2 or xy.shape[1] != 2:
        raise ValueError(f"a path is an (N, 2) array of x, y; got shape {xy.shape}")
    return xy


def path_length(path: ArrayLike) -> float:
    """Total length of a polyline (m).

    Args:
        path: ``(N, 2)`` positions.

    Returns:
        The sum of segment lengths; 0 for fewer than two points.
    """
    xy = _as_path(path)
    if len(xy) < 2:
        return 0.0
    return float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum())


def resample(path: ArrayLike, spacing: float = DEFAULT_SPACING) -> NDArray[np.float64]:
    """Resample a polyline at a fixed arc-length spacing.

    Args:
        path: ``(N, 2)`` positions.
        spacing: Distance between consecutive output points (m).

    Returns:
        ``(M, 2)`` points from the first to the last point of ``path``, ``spacing`` apart along it
        (the last gap may be shorter).
    """
    if spacing <= 0:
        raise ValueError(f"spacing must be positive, got {spacing}")
    xy = _as_path(path)
    if len(xy) < 2:
        return xy.copy()
    seg = np.linalg.norm(np.diff(xy, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = s[-1]
    if total == 0.0:
        return xy[:1].copy()
    stations = np.arange(0.0, total, spacing)
    stations = np.append(stations, total) if total - stations[-1] > 1e-9 else stations
    return np.column_stack([np.interp(stations, s, xy[:, 0]), np.interp(stations, s, xy[:, 1])])


def headings(path: ArrayLike) -> NDArray[np.float64]:
    """Heading (rad) of each segment of a polyline."""
    d = np.diff(_as_path(path), axis=0)
    return np.arctan2(d[:, 1], d[:, 0])


def wrap_angle(angle: ArrayLike) -> NDArray[np.float64]:
    """Wrap angles to ``(-pi, pi]``."""
    a = np.asarray(angle, dtype=np.float64)
    wrapped = np.mod(a + np.pi, 2 * np.pi) - np.pi
    return np.where(wrapped == -np.pi, np.pi, wrapped)


def turning_points(
    path: ArrayLike,
    angle_threshold: float = DEFAULT_TURN_THRESHOLD,
    spacing: float = DEFAULT_SPACING,
) -> int:
    """Count the turning points of a path.

    The path is resampled every ``spacing`` metres; consecutive resampled segments whose heading
    changes in the same direction are merged into one bend, and a bend whose total heading change
    exceeds ``angle_threshold`` is one turning point. A smooth arc of 90 degrees therefore counts
    once, as does a sharp corner; a slalom counts each swing.

    Args:
        path: ``(N, 2)`` positions.
        angle_threshold: Minimum heading change of a bend (rad).
        spacing: Resampling distance (m) that removes sub-step jitter.

    Returns:
        The number of turning points.
    """
    pts = resample(path, spacing)
    if len(pts) < 3:
        return 0
    dtheta = wrap_angle(np.diff(headings(pts)))
    # Changes below a tenth of the threshold per sample are straight driving (jitter or noise).
    quiet = math.radians(1.0) if angle_threshold > math.radians(10) else angle_threshold / 10
    count = 0
    bend = 0.0
    for d in dtheta:
        if abs(d) < quiet or (bend != 0.0 and math.copysign(1.0, d) != math.copysign(1.0, bend)):
            if abs(bend) > angle_threshold:
                count += 1
            bend = 0.0 if abs(d) < quiet else float(d)
        else:
            bend += float(d)
    if abs(bend) > angle_threshold:
        count += 1
    return count


def spl(success: bool, path_len: float, reference_len: float) -> float:
    """Success weighted by Path Length (Anderson et al. 2018, "On Evaluation of Embodied Agents").

    Args:
        success: Whether the episode reached the goal.
        path_len: Length of the driven path (m).
        reference_len: Length of the shortest (reference) path (m).

    Returns:
        ``success * reference / max(path, reference)``, in [0, 1].
    """
    if not success or reference_len <= 0:
        return 0.0
    return float(reference_len / max(path_len, reference_len))


def smoothness(path: ArrayLike, spacing: float = DEFAULT_SPACING) -> float:
    """Mean absolute curvature of the resampled path (rad/m); 0 for a straight line."""
    pts = resample(path, spacing)
    if len(pts) < 3:
        return 0.0
    dtheta = np.abs(wrap_angle(np.diff(headings(pts))))
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    return float(dtheta.sum() / max(seg[1:].sum(), 1e-9))


__all__ = [
    "DEFAULT_SPACING",
    "DEFAULT_TURN_THRESHOLD",
    "headings",
    "path_length",
    "resample",
    "smoothness",
    "spl",
    "turning_points",
    "wrap_angle",
]
