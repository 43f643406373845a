"""Kinematic models of a skid-steer robot: rim speeds to body twist, fitted to runs.

The four models Baril et al. 2020 compare on a skid-steer robot's logs, each mapping the
left and right rim speeds ``(l, r)`` to the chassis twist ``(v_x, v_y, omega)``:

- :class:`IdealDifferentialDrive`: ``v_x = (l + r) / 2``, ``omega = (r - l) / B``; nothing fitted.
- :class:`ExtendedDifferentialDrive`: side-speed factors and the track-width factor (Mandow et
  al. 2007): ``v_x = (a_l l + a_r r) / 2``, ``omega = (a_r r - a_l l) / (chi B)``.
- :class:`RadiusOfCurvature`: chi as a function of the turn radius (Wang et al. 2015's form),
  ``omega = (r - l) / (chi(lambda) B)``, ``chi = 1 + a / (1 + b sqrt(lambda))``.
- :class:`FullLinear`: ``(v_x, v_y, omega) = A (l, r)`` with all six entries of ``A`` free.

Only the full linear model predicts a lateral speed; the others predict none.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


class KinematicModel:
    """A model fitted to runs: ``fit(rims, twists)``, then ``predict(rims)``.

    Args:
        track: The robot's track ``B`` (m).
    """

    name = ""
    """Its short name."""

    def __init__(self, track: float) -> None:
        self.track = track

    def fit(self, rims: NDArray[np.float64], twists: NDArray[np.float64]) -> None:
        """Fit the parameters (least squares on ``v_x`` and ``omega B / 2``).

        Args:
            rims: ``(n, 2)`` rim speeds (left, right; m/s).
            twists: ``(n, 3)`` measured ``(v_x, v_y, omega)`` (m/s, m/s, rad/s).
        """
        raise NotImplementedError

    def predict(self, rims: NDArray[np.float64]) -> NDArray[np.float64]:
        """The twists ``(n, 3)`` the model gives for ``(n, 2)`` rim speeds."""
        raise NotImplementedError

    def describe(self) -> str:
        """Its fitted parameters, as printed."""
        return "no parameters"

    def _twists(self, vx: NDArray[np.float64], omega: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.stack([vx, np.zeros_like(vx), omega], axis=1)


class IdealDifferentialDrive(KinematicModel):
    """Wheels that roll without slip on a two-wheel axle of width ``B``."""

    name = "ideal differential drive"

    def fit(self, rims: NDArray[np.float64], twists: NDArray[np.float64]) -> None:
        """Nothing to fit: the model has no parameters."""

    def predict(self, rims: NDArray[np.float64]) -> NDArray[np.float64]:
        """See :meth:`KinematicModel.predict`."""
        return self._twists(rims.mean(axis=1), (rims[:, 1] - rims[:, 0]) / self.track)


class ExtendedDifferentialDrive(KinematicModel):
    """Side-speed factors ``a_l``, ``a_r`` and one track-width factor ``chi``."""

    name = "extended differential drive"

    def __init__(self, track: float) -> None:
        super().__init__(track)
        self.alpha = np.ones(2)
        self.chi = 1.0

    def _design(self, rims: NDArray[np.float64], chi: float) -> NDArray[np.float64]:
        half = np.stack([rims[:, 0], rims[:, 1]], axis=1) / 2
        turn = np.stack([-rims[:, 0], rims[:, 1]], axis=1) / (2 * chi)
        return np.concatenate([half, turn])

    def fit(self, rims: NDArray[np.float64], twists: NDArray[np.float64]) -> None:
        """See :meth:`KinematicModel.fit`; for each chi on a grid the factors are linear."""
        target = np.concatenate([twists[:, 0], twists[:, 2] * self.track / 2])
        best = np.inf
        for chi in np.arange(1.0, 2.5, 0.0005):
            design = self._design(rims, float(chi))
            alpha = np.linalg.lstsq(design, target, rcond=None)[0]
            err = float(np.sum((design @ alpha - target) ** 2))
            if err < best:
                best, self.alpha, self.chi = err, alpha, float(chi)

    def predict(self, rims: NDArray[np.float64]) -> NDArray[np.float64]:
        """See :meth:`KinematicModel.predict`."""
        left, right = self.alpha[0] * rims[:, 0], self.alpha[1] * rims[:, 1]
        return self._twists((left + right) / 2, (right - left) / (self.chi * self.track))

    def describe(self) -> str:
        """See :meth:`KinematicModel.describe`."""
        return f"a_l {self.alpha[0]:.4f}, a_r {self.alpha[1]:.4f}, chi {self.chi:.4f}"


class RadiusOfCurvature(KinematicModel):
    """chi of the turn radius, ``1 + a / (1 + b sqrt(lambda))``, lambda = radius / (B / 2)."""

    name = "radius of curvature"

    def __init__(self, track: float) -> None:
        super().__init__(track)
        self.a, self.b = 0.0, 0.0

    def _omega(
        self, rims: NDArray[np.float64], a: NDArray[np.float64], b: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """Yaw rates, ``(len(a), n)``: chi solved by fixed-point from the kinematic ratio."""
        diff = rims[:, 1] - rims[:, 0]
        ratio = np.abs(rims.sum(axis=1)) / np.maximum(np.abs(diff), 1e-12)
        chi = np.ones((len(a), len(rims)))
        for _ in range(30):
            chi = 1 + a[:, None] / (1 + b[:, None] * np.sqrt(chi * ratio))
        omega: NDArray[np.float64] = diff / (chi * self.track)
        return omega

    def fit(self, rims: NDArray[np.float64], twists: NDArray[np.float64]) -> None:
        """See :meth:`KinematicModel.fit`; ``(a, b)`` by a grid, then a finer one about it."""
        centre, step = np.array([1.0, 1.0]), np.array([0.02, 0.02])
        for _ in range(4):
            ga = np.clip(centre[0] + step[0] * np.arange(-50, 51), 0.0, None)
            gb = np.clip(centre[1] + step[1] * np.arange(-50, 51), 0.0, None)
            a, b = (g.ravel() for g in np.meshgrid(ga, gb, indexing="ij"))
            err = np.sum((self._omega(rims, a, b) - twists[:, 2]) ** 2, axis=1)
            k = int(np.argmin(err))
            centre, step = np.array([a[k], b[k]]), step / 10
        self.a, self.b = float(centre[0]), float(centre[1])

    def predict(self, rims: NDArray[np.float64]) -> NDArray[np.float64]:
        """See :meth:`KinematicModel.predict`."""
        omega = self._omega(rims, np.array([self.a]), np.array([self.b]))[0]
        return self._twists(rims.mean(axis=1), omega)

    def describe(self) -> str:
        """See :meth:`KinematicModel.describe`."""
        return f"a {self.a:.4f}, b {self.b:.4f}"


class FullLinear(KinematicModel):
    """``(v_x, v_y, omega) = A (l, r)``, six free entries."""

    name = "full linear"

    def __init__(self, track: float) -> None:
        super().__init__(track)
        self.matrix: NDArray[np.float64] = np.zeros((3, 2))

    def fit(self, rims: NDArray[np.float64], twists: NDArray[np.float64]) -> None:
        """See :meth:`KinematicModel.fit` (each twist component by least squares)."""
        self.matrix = np.asarray(np.linalg.lstsq(rims, twists, rcond=None)[0].T, np.float64)

    def predict(self, rims: NDArray[np.float64]) -> NDArray[np.float64]:
        """See :meth:`KinematicModel.predict`."""
        return rims @ self.matrix.T

    def describe(self) -> str:
        """See :meth:`KinematicModel.describe`."""
        return "A = " + np.array2string(self.matrix, precision=4, separator=", ").replace("\n", "")


MODELS: tuple[type[KinematicModel], ...] = (
    IdealDifferentialDrive,
    ExtendedDifferentialDrive,
    RadiusOfCurvature,
    FullLinear,
)
"""The four models, in Baril et al.'s order."""


def twist_error(
    track: float, predicted: NDArray[np.float64], measured: NDArray[np.float64]
) -> float:
    """RMS error (m/s) of the forward speed and the yaw rate times half the track, together.

    The lateral speed is left out: only the full linear model predicts one (see
    :func:`lateral_error`).

    Args:
        track: The robot's track (m), which turns a yaw-rate error into a rim-speed one.
        predicted: ``(n, 3)`` twists.
        measured: ``(n, 3)`` twists.

    Returns:
        The error.
    """
    diff = (predicted - measured) * np.array([1.0, 0.0, track / 2])
    return float(np.sqrt(np.mean(np.sum(diff**2, axis=1))))


def lateral_error(predicted: NDArray[np.float64], measured: NDArray[np.float64]) -> float:
    """RMS error (m/s) of the lateral speed ``v_y``."""
    return float(np.sqrt(np.mean((predicted[:, 1] - measured[:, 1]) ** 2)))
