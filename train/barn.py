"""The BARN score of an episode: success weighted by how near the optimal time it drove.

The BARN score follows the BARN Challenge (Xiao et al. 2022, "Autonomous Ground Navigation in
Highly Constrained Spaces: Lessons Learned From the BARN Challenge at ICRA 2022", IEEE RAM) on the
BARN worlds of Perille et al. 2020 ("Benchmarking Metric Ground Navigation", SSRR):
``success * OT / clip(AT, 2 OT, 8 OT)`` with ``OT = reference length / top speed`` the optimal
time and ``AT`` the time taken. The clip bounds the score to ``[1/8, 1/2]`` for a success: driving
faster than twice the optimal time earns nothing more, and a success slower than eight times it
still earns 1/8. Here the reference length is the world's A* reference path and the top speed the
forward speed of the straight-ahead action (the fastest the action set drives). Evaluation
(:mod:`p3at_mj_train.evaluate`) scores every episode with it; the benchmark compares the scores
(:mod:`p3at_mj_train.bench.statistics.comparable`).
"""

from __future__ import annotations

import math

BARN_CLIP = (2.0, 8.0)
"""The clip of the time taken, in multiples of the optimal time (BARN Challenge)."""


def barn_score(
    success: bool, time_taken: float | None, reference_length: float, top_speed: float
) -> float:
    """The BARN score of one episode: ``success * OT / clip(AT, 2 OT, 8 OT)``.

    Args:
        success: Whether the goal was reached.
        time_taken: Seconds to the goal (ignored for a failure).
        reference_length: Length of the world's reference path (m).
        top_speed: The robot's top forward speed (m/s).

    Returns:
        0 for a failure, otherwise in ``[1/8, 1/2]``.

    Raises:
        ValueError: A non-positive top speed or reference length, or a success without a time.
    """
    if top_speed <= 0 or reference_length <= 0:
        raise ValueError(
            f"top_speed and reference_length must be positive: {top_speed}, {reference_length}"
        )
    if not success:
        return 0.0
    if time_taken is None or not math.isfinite(time_taken):
        raise ValueError("a successful episode needs its time to the goal")
    ot = reference_length / top_speed
    low, high = BARN_CLIP
    return ot / min(max(time_taken, low * ot), high * ot)


__all__ = ["BARN_CLIP", "barn_score"]
