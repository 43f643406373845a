"""A compiled world bound for stepping: its data and the views into it the env's step reads."""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from p3at_mj.robot import RobotIds, set_ray_period
from p3at_mj.scene import CONTACT_SENSOR


@dataclass(frozen=True)
class BoundModel:
    """One compiled world bound for stepping: its data and the views into it the step reads."""

    model: mujoco.MjModel
    data: mujoco.MjData
    ids: RobotIds
    rays: NDArray[np.float64]
    """The rangefinders' readings in ``data.sensordata``."""
    contact: NDArray[np.float64]
    """The chassis contact sensor's reading in ``data.sensordata``."""
    xy: NDArray[np.float64]
    """The robot's planar position in ``data.qpos``."""
    quat: NDArray[np.float64]
    """The robot's orientation quaternion in ``data.qpos``."""


def bind(model: mujoco.MjModel, control_period: float) -> BoundModel:
    """Make a data for ``model`` and the views into it that a :class:`~p3at_mj.env.NavEnv` reads.

    Also sets the rangefinders' period to the control period rounded to whole physics steps.

    Args:
        model: A compiled world (:func:`p3at_mj.scene.build_model`).
        control_period: The env's requested control period (s).

    Returns:
        The bound model.

    Raises:
        ValueError: The robot's rangefinders are not consecutive sensors.
    """
    data = mujoco.MjData(model)
    ids = RobotIds.from_model(model)
    n_substeps = max(1, round(control_period / model.opt.timestep))
    set_ray_period(model, n_substeps * model.opt.timestep)
    adr = np.asarray(ids.ray_adr)
    if not np.all(np.diff(adr) == 1):
        raise ValueError("the robot's rangefinders must be consecutive sensors")
    rays = data.sensordata[adr[0] : adr[-1] + 1]
    contact_adr = int(model.sensor_adr[model.sensor(CONTACT_SENSOR).id])
    contact = data.sensordata[contact_adr : contact_adr + 1]
    a = ids.root_qpos
    return BoundModel(
        model, data, ids, rays, contact, data.qpos[a : a + 2], data.qpos[a + 3 : a + 7]
    )
