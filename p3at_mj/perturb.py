"""What the real robot meets beyond the model: floor friction, mass, motor gain and lidar mount.

A :class:`Perturbation` changes a compiled world's model in place, between episodes, through the
fields MuJoCo reads at every step (no recompilation):

* ``friction_scale``: the sliding friction of every geom and contact pair (``geom_friction``,
  ``pair_friction``). A contact takes the friction of its geom with the higher priority, the
  wheel's (``assets/p3at.xml``), so the wheels' grip on the floor scales by the factor.
* ``mass_scale``: the mass and rotational inertia of every body of the robot (``body_mass``,
  ``body_inertia``), then ``mj_setConst`` recomputes what the compiler derived from them.
* ``motor_gain_scale``: the velocity servos' gain ``kv`` (``actuator_gainprm[0]`` and the bias
  ``-kv`` in ``actuator_biasprm[2]``); the torque limit stays.
* ``mount_yaw_deg``: the lidar body turned about its vertical axis (``body_quat``), so every ray
  looks that much to the left while the policy reads it as mounted straight.

The drive's feed-forward (:class:`p3at_mj.robot.DifferentialDrive`) keeps the nominal robot it
read at the env's first world: the controller does not know the perturbation, as on the real
robot. :func:`reapply` puts back the previous episode's nominal values before it applies the next
perturbation, so an episode without one drives the model as compiled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import mujoco
import numpy as np
from numpy.typing import NDArray

from p3at_mj.errors import InputError
from p3at_mj.robot import RobotIds


@dataclass(frozen=True)
class Perturbation:
    """Scale factors and offsets of the robot's physics, applied at a reset (1 and 0: nominal).

    Attributes:
        friction_scale: Factor on every sliding friction coefficient.
        mass_scale: Factor on the robot's masses and inertias.
        motor_gain_scale: Factor on the wheel servos' velocity gain.
        mount_yaw_deg: Yaw of the lidar mount (deg, left positive).

    Raises:
        InputError: A factor is not positive and finite, or the yaw not finite.
    """

    friction_scale: float = 1.0
    mass_scale: float = 1.0
    motor_gain_scale: float = 1.0
    mount_yaw_deg: float = 0.0

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            scale = f.name.endswith("_scale")
            if not math.isfinite(value) or (scale and value <= 0):
                wanted = "positive and finite" if scale else "finite"
                raise InputError(f"Perturbation {f.name} must be {wanted}, got {value!r}")

    @property
    def nominal(self) -> bool:
        """Whether it changes nothing."""
        return self == Perturbation()


@dataclass
class Applied:
    """A perturbation applied to one model: the fields it changed, with their nominal values."""

    model: mujoco.MjModel
    data: mujoco.MjData
    nominal: dict[str, NDArray[np.float64]] = field(default_factory=dict)
    set_const: bool = False

    def restore(self) -> None:
        """Write the nominal values back (and rerun ``mj_setConst`` after a mass change)."""
        for name, values in self.nominal.items():
            getattr(self.model, name)[...] = values
        if self.set_const:
            mujoco.mj_setConst(self.model, self.data)


def apply(
    model: mujoco.MjModel, data: mujoco.MjData, ids: RobotIds, perturbation: Perturbation
) -> Applied:
    """Change ``model`` in place as ``perturbation`` says.

    Args:
        model: A compiled world holding the robot, at its nominal values.
        data: Its data (``mj_setConst`` works in it; reset it afterwards).
        ids: The robot's ids in ``model``.
        perturbation: What to change.

    Returns:
        What was changed, to :meth:`Applied.restore` it.
    """
    done = Applied(model, data)

    def scale(name: str, index: tuple[object, ...], factor: float) -> None:
        array = getattr(model, name)
        if name not in done.nominal:
            done.nominal[name] = array.copy()
        array[index] *= factor

    p = perturbation
    if p.friction_scale != 1.0:
        scale("geom_friction", (slice(None), 0), p.friction_scale)
        if model.npair:
            scale("pair_friction", (slice(None), slice(0, 2)), p.friction_scale)
    if p.mass_scale != 1.0:
        robot = np.flatnonzero(model.body_rootid == ids.base_body)
        scale("body_mass", (robot,), p.mass_scale)
        scale("body_inertia", (robot,), p.mass_scale)
        mujoco.mj_setConst(model, data)
        done.set_const = True
    if p.motor_gain_scale != 1.0:
        actuators = list(ids.actuators)
        scale("actuator_gainprm", (actuators, 0), p.motor_gain_scale)
        scale("actuator_biasprm", (actuators, 2), p.motor_gain_scale)
    if p.mount_yaw_deg != 0.0:
        body = int(model.site_bodyid[ids.lidar_site])
        done.nominal["body_quat"] = model.body_quat.copy()
        yaw, turned = np.empty(4), np.empty(4)
        mujoco.mju_axisAngle2Quat(yaw, np.array([0.0, 0.0, 1.0]), math.radians(p.mount_yaw_deg))
        mujoco.mju_mulQuat(turned, yaw, model.body_quat[body])
        model.body_quat[body] = turned
    return done


def reapply(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    ids: RobotIds,
    perturbation: Perturbation | None,
    previous: Applied | None,
) -> Applied | None:
    """At a reset: undo the previous episode's perturbation, then apply this episode's.

    Args:
        model: The world this episode drives.
        data: Its data.
        ids: The robot's ids in ``model``.
        perturbation: This episode's perturbation (None or nominal: none).
        previous: What the previous episode's :func:`apply` changed, or None.

    Returns:
        What this episode changed, or None when it changed nothing.
    """
    if previous is not None:
        previous.restore()
    if perturbation is None or perturbation.nominal:
        return None
    return apply(model, data, ids, perturbation)
