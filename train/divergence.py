"""The divergence guard: a training whose TD loss is no longer finite stops at once.

A learning rate far too high (``--learning-rate 1e6``) drives the network's weights to overflow
within a few updates; from then on every update is NaN and the run would train nothing. The
training loop checks each update's loss (:func:`check_loss`, a comparison that changes nothing
in a finite run) and ends the run with :class:`DivergedError` when it is NaN or infinite. The
run writes no checkpoint at that point: ``last.pt`` stays the one written before the divergence
(``--resume`` would only diverge again: start anew with a lower learning rate).
"""

from __future__ import annotations

import math
from pathlib import Path

from p3at_mj.errors import P3atError


class DivergedError(P3atError):
    """The training diverged: an update's TD loss is NaN or infinite (``p3at train`` exits 1).

    Attributes:
        step: The environment step whose update diverged.
        loss: The loss.
    """

    exit_code = 1

    def __init__(self, step: int, loss: float, where: str = "") -> None:
        self.step, self.loss = step, loss
        super().__init__(
            f"training diverged at step {step}: the TD loss is {loss}{where}; "
            "lower --learning-rate (or --max-grad-norm) and start the run again"
        )

    def in_run(self, out: Path) -> DivergedError:
        """The same error, saying which checkpoint of the run in ``out`` is kept."""
        last = out / "last.pt"
        kept = f"{last} is the checkpoint from before it" if last.is_file() else "no checkpoint"
        return DivergedError(self.step, self.loss, f" ({kept})")


def check_loss(loss: float, step: int) -> None:
    """Raise :class:`DivergedError` when the loss of the update at ``step`` is not finite."""
    if not math.isfinite(loss):
        raise DivergedError(step, loss)


__all__ = ["DivergedError", "check_loss"]
