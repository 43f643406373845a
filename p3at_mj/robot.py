"""The Pioneer 3-AT: names in ``assets/p3at.xml``, its dimensions and the skid-steer drive.

Every dimension is read from the compiled MuJoCo model (:meth:`RobotParams.from_model`); this module
holds no second copy of them. The one number that is not geometry, the effective track-width
factor :data:`CHI`, is a calibrated constant (see ``docs/calibration.md``).

Using the rangefinders in an environment
----------------------------------------
The nine rangefinders ``range_0`` ... ``range_8`` and the IMU (accelerometer, gyro) carry
``nsample="1" interval="P phase"`` so MuJoCo computes them only once per control period ``P``
instead of on every physics step (the sensor ``interval`` attribute, MuJoCo >= 3.5): the rays are
cast, and the accelerometer's extra dynamics pass is run, in one substep of each control step.
The chassis contact sensor of the worlds is computed every step.

An environment that steps physics ``n_substeps`` times per control step must:

1. Once per compiled model, call :func:`set_ray_period` with the control period
   (``n_substeps * model.opt.timestep``; the MJCF default is 0.1 s).
2. After every reset (``mj_resetData`` / ``mj_resetDataKeyframe`` and any ``qpos`` edits), call
   :func:`refresh_rays`: it runs ``mj_forward`` with the rays forced on, so ``sensordata`` holds
   the rays of the start pose, and phases the sensors so the next cast happens in the last
   substep of every control step.
3. Each control step: write ``data.ctrl``, call ``mj_step`` ``n_substeps`` times and read the rays
   from ``data.sensordata`` (use :class:`RobotIds` ``.ray_adr``). The rays were cast in the last
   substep, i.e. from the pose one physics timestep before the end of the control step.

Do not call ``mj_step`` a different number of times per control step, or the rays are cast at a
different substep. A ray that hits nothing within the cutoff reads ``-1``; a hit farther than the
cutoff is clipped to the cutoff (10 m).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

import p3at_mj
from p3at_mj import skid
from p3at_mj.errors import InputError

BASE_LINK = "base_link"
"""The chassis body; it carries the free joint :data:`ROOT_JOINT`."""

ROOT_JOINT = "root"
"""The free joint of the chassis."""

CHASSIS_GEOM = "chassis"
"""The chassis collision box (the footprint that touches obstacles)."""

WHEEL_JOINTS = (
    "front_left_wheel",
    "front_right_wheel",
    "rear_left_wheel",
    "rear_right_wheel",
)
"""Wheel hinge joints in actuator order (fl, fr, rl, rr)."""

WHEEL_ACTUATORS = WHEEL_JOINTS
"""Velocity actuators, named after their joints, in actuator order."""

WHEEL_GEOMS = WHEEL_JOINTS
"""Wheel collision geoms, named after their joints."""

LIDAR = "lidar"
"""The lidar body and the site at its centre (where the rays start)."""

NUM_RAYS = 9
"""Number of rangefinder rays, right (-90 deg) to left (+90 deg)."""

RAY_SITES = tuple(f"ray_{i}" for i in range(NUM_RAYS))
"""Rangefinder sites; the site z-axis points along the ray."""

RAY_SENSORS = tuple(f"range_{i}" for i in range(NUM_RAYS))
"""Rangefinder sensors, one per site in :data:`RAY_SITES`."""

IMU_SITE = "imu"
"""The IMU site."""

IMU_ACCELEROMETER = "imu_acc"
"""Accelerometer sensor at :data:`IMU_SITE`."""

IMU_GYRO = "imu_gyro"
"""Gyro sensor at :data:`IMU_SITE`."""

HOME_KEY = "home"
"""The keyframe with the robot at rest on the floor at the origin."""

CHI = 1.50
"""Constant effective track-width factor of ``DifferentialDrive(robot, chi=CHI)``.

yaw rate = (v_r - v_l) / (chi * track) with v the commanded rim speeds. The default drive does not
use it: it inverts the skid-steer model (:mod:`p3at_mj.skid`, see :data:`SLIP_SCALE`), because the
ratio of commanded wheel speeds to yaw rate varies from 1.40 to 1.55 with the turn radius and
speed (``docs/calibration.md``). The real P3-AT measures 1.41-1.47 (Wang et al. 2015, Sensors
15(5):9681); ARIA's DiffConvFactor 0.0034/mm implies about 1.49. For isotropic Coulomb friction and
equal wheel loads, spinning in place gives chi = 1 + (wheelbase/track)**2 = 1.47.
"""

SLIP_SCALE = 0.03
"""Slip speed (m/s) of the friction law the default drive's feed-forward assumes.

MuJoCo's soft friction is not Coulomb's at small slip: it rises with the slip over a few cm/s, so
on wide arcs the wheel servos hold less torque (and give way less) than under Coulomb's law.
``f = -mu N s / sqrt(|s|^2 + SLIP_SCALE^2)`` reproduces the commanded-speed chi of
``assets/scene.xml`` within 1.3 % from spins to straight lines (``benchmarks/calibrate_drive.py``).
"""


@dataclass(frozen=True)
class RobotParams:
    """Dimensions and limits of the robot, read from a compiled model.

    Attributes:
        wheel_radius: Wheel radius (m).
        track: Lateral distance between left and right wheel centres (m).
        wheelbase: Longitudinal distance between front and rear axles (m).
        body_length: Footprint length of the chassis collision box (m).
        body_width: Footprint width of the chassis collision box (m).
        body_height: Top of the chassis above the floor (m).
        half_width: Half of ``body_width`` (m).
        half_length: Half of ``body_length`` (m).
        footprint_radius: Radius of the circle around the footprint, centred on ``base_link`` (m).
        mass: Total mass of the robot (kg).
        max_wheel_speed: Wheel angular speed limit of the actuators (rad/s).
        ray_angles: Ray directions in the chassis frame, right to left (rad, 0 = forward).
        ray_range: Rangefinder cutoff (m).
        lidar_height: Height of the ray origins above the floor (m).
        lidar_offset: ``(x, y)`` of the ray origin in the chassis frame (m).
        chi: Constant effective track-width factor (see :data:`CHI`).
        contacts: The wheels' floor contacts, mass, friction and servo gain: the skid-steer model
            the default :class:`DifferentialDrive` inverts (None: a constant-chi drive).
    """

    wheel_radius: float
    track: float
    wheelbase: float
    body_length: float
    body_width: float
    body_height: float
    half_width: float
    half_length: float
    footprint_radius: float
    mass: float
    max_wheel_speed: float
    ray_angles: tuple[float, ...]
    ray_range: float
    lidar_height: float
    lidar_offset: tuple[float, float]
    chi: float = CHI
    contacts: skid.Contacts | None = dataclasses.field(default=None, compare=False)

    @property
    def max_rim_speed(self) -> float:
        """Rim speed at the wheel speed limit (m/s)."""
        return self.max_wheel_speed * self.wheel_radius

    @classmethod
    def from_model(cls, model: mujoco.MjModel, prefix: str = "") -> RobotParams:
        """Read the robot's dimensions from a compiled model holding it.

        Works for ``assets/p3at.xml`` alone, ``assets/scene.xml`` and worlds the robot was
        attached to (pass the attach ``prefix`` if one was used).

        Args:
            model: A compiled model that contains the robot.
            prefix: Name prefix the robot's elements carry in ``model``.

        Returns:
            The robot's dimensions and limits.
        """
        ids = RobotIds.from_model(model, prefix)
        # Kinematics at qpos0 with the chassis frame as reference (only relative poses matter).
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        base_pos = data.xpos[ids.base_body].copy()
        base_rot = data.xmat[ids.base_body].reshape(3, 3).copy()

        def local(pos: NDArray[np.float64]) -> NDArray[np.float64]:
            moved: NDArray[np.float64] = base_rot.T @ (pos - base_pos)
            return moved

        wheel_pos = np.array([local(data.xpos[model.geom_bodyid[g]]) for g in ids.wheel_geoms])
        fl, fr, rl, _ = wheel_pos
        track = float(abs(fl[1] - fr[1]))
        wheelbase = float(abs(fl[0] - rl[0]))
        wheel_geom = ids.wheel_geoms[0]
        # Cylinder radius, or the sphere / ellipsoid semi-axis along chassis x: the rolling radius.
        wheel_radius = float(model.geom_size[wheel_geom][0])
        floor_z = float(wheel_pos[:, 2].mean()) - wheel_radius

        chassis = ids.chassis_geom
        half = model.geom_size[chassis]
        chassis_pos = local(data.geom_xpos[chassis])
        body_height = float(chassis_pos[2] + half[2] - floor_z)

        angles = []
        for site in ids.ray_sites:
            z_axis = base_rot.T @ data.site_xmat[site].reshape(3, 3)[:, 2]
            angles.append(math.atan2(z_axis[1], z_axis[0]))
        lidar = local(data.site_xpos[ids.lidar_site])
        cutoffs = model.sensor_cutoff[list(ids.ray_sensors)]
        limits = np.abs(model.actuator_ctrlrange[list(ids.actuators)])
        return cls(
            wheel_radius=wheel_radius,
            track=track,
            wheelbase=wheelbase,
            body_length=float(2 * half[0]),
            body_width=float(2 * half[1]),
            body_height=body_height,
            half_width=float(half[1]),
            half_length=float(half[0]),
            footprint_radius=float(
                math.hypot(abs(chassis_pos[0]) + half[0], abs(chassis_pos[1]) + half[1])
            ),
            mass=float(model.body_subtreemass[ids.base_body]),
            max_wheel_speed=float(limits.min()),
            ray_angles=tuple(angles),
            ray_range=float(cutoffs.min()),
            lidar_height=float(lidar[2] - floor_z),
            lidar_offset=(float(lidar[0]), float(lidar[1])),
            contacts=dataclasses.replace(
                skid.robot_contacts(model, ids.wheel_geoms), slip_scale=SLIP_SCALE
            ),
        )


@dataclass(frozen=True)
class RobotIds:
    """Ids and addresses of the robot's elements in one compiled model (looked up once).

    Attributes:
        base_body: Body id of ``base_link``.
        root_qpos: ``qpos`` address of the free joint (x, y, z, qw, qx, qy, qz).
        root_dof: ``qvel`` address of the free joint (vx, vy, vz, wx, wy, wz; world frame).
        chassis_geom: Geom id of the chassis collision box.
        wheel_joints: Joint ids, actuator order.
        wheel_qpos: ``qpos`` addresses of the wheel hinges.
        wheel_dofs: ``qvel`` addresses of the wheel hinges.
        wheel_geoms: Wheel collision geom ids.
        actuators: Actuator ids (fl, fr, rl, rr).
        lidar_site: Site id of ``lidar``.
        ray_sites: Site ids of ``ray_0`` ... ``ray_8``.
        ray_sensors: Sensor ids of ``range_0`` ... ``range_8``.
        periodic_sensors: Sensor ids computed once per control period: the rays and the IMU.
        ray_adr: ``sensordata`` addresses of the rays.
        imu_site: Site id of ``imu``.
        accel_adr: ``sensordata`` address of the accelerometer (3 values).
        gyro_adr: ``sensordata`` address of the gyro (3 values).
        home_key: Keyframe id of ``home``, or -1 where the model has none.
    """

    base_body: int
    root_qpos: int
    root_dof: int
    chassis_geom: int
    wheel_joints: tuple[int, ...]
    wheel_qpos: tuple[int, ...]
    wheel_dofs: tuple[int, ...]
    wheel_geoms: tuple[int, ...]
    actuators: tuple[int, ...]
    lidar_site: int
    ray_sites: tuple[int, ...]
    ray_sensors: tuple[int, ...]
    periodic_sensors: tuple[int, ...]
    ray_adr: tuple[int, ...]
    imu_site: int
    accel_adr: int
    gyro_adr: int
    home_key: int

    @classmethod
    def from_model(cls, model: mujoco.MjModel, prefix: str = "") -> RobotIds:
        """Look the robot's names up in ``model``.

        Args:
            model: A compiled model that contains the robot.
            prefix: Name prefix the robot's elements carry in ``model``.

        Returns:
            The ids.

        Raises:
            KeyError: A name from the table in ``docs/architecture.md`` is missing.
        """

        def find(kind: mujoco.mjtObj, name: str) -> int:
            # mujoco's bindings ship no types: the id is an int
            idx: int = mujoco.mj_name2id(model, kind, prefix + name)
            if idx < 0:
                raise KeyError(f"the model has no {kind.name[6:].lower()} named {prefix + name!r}")
            return idx

        obj = mujoco.mjtObj
        root = find(obj.mjOBJ_JOINT, ROOT_JOINT)
        joints = tuple(find(obj.mjOBJ_JOINT, n) for n in WHEEL_JOINTS)
        sensors = tuple(find(obj.mjOBJ_SENSOR, n) for n in RAY_SENSORS)
        return cls(
            base_body=find(obj.mjOBJ_BODY, BASE_LINK),
            root_qpos=int(model.jnt_qposadr[root]),
            root_dof=int(model.jnt_dofadr[root]),
            chassis_geom=find(obj.mjOBJ_GEOM, CHASSIS_GEOM),
            wheel_joints=joints,
            wheel_qpos=tuple(int(model.jnt_qposadr[j]) for j in joints),
            wheel_dofs=tuple(int(model.jnt_dofadr[j]) for j in joints),
            wheel_geoms=tuple(find(obj.mjOBJ_GEOM, n) for n in WHEEL_GEOMS),
            actuators=tuple(find(obj.mjOBJ_ACTUATOR, n) for n in WHEEL_ACTUATORS),
            lidar_site=find(obj.mjOBJ_SITE, LIDAR),
            ray_sites=tuple(find(obj.mjOBJ_SITE, n) for n in RAY_SITES),
            ray_sensors=sensors,
            periodic_sensors=sensors
            + tuple(find(obj.mjOBJ_SENSOR, n) for n in (IMU_ACCELEROMETER, IMU_GYRO)),
            ray_adr=tuple(int(model.sensor_adr[s]) for s in sensors),
            imu_site=find(obj.mjOBJ_SITE, IMU_SITE),
            accel_adr=int(model.sensor_adr[find(obj.mjOBJ_SENSOR, IMU_ACCELEROMETER)]),
            gyro_adr=int(model.sensor_adr[find(obj.mjOBJ_SENSOR, IMU_GYRO)]),
            home_key=mujoco.mj_name2id(model, obj.mjOBJ_KEY, prefix + HOME_KEY),
        )


def load_robot_model() -> mujoco.MjModel:
    """Compile ``assets/p3at.xml`` (the robot alone, no floor)."""
    return mujoco.MjModel.from_xml_path(str(p3at_mj.ROBOT_XML))


def load_scene_model() -> mujoco.MjModel:
    """Compile ``assets/scene.xml`` (the robot on a flat floor)."""
    return mujoco.MjModel.from_xml_path(str(p3at_mj.SCENE_XML))


def copy_physics_options(spec: mujoco.MjSpec) -> None:
    """Give ``spec`` the physics options of ``assets/p3at.xml``.

    ``MjSpec.attach`` keeps the parent's ``<option>``; a world spec that the robot is attached to
    must call this so the robot drives as calibrated (timestep, integrator, friction cone,
    solver tolerance).

    Args:
        spec: The spec to modify in place (e.g. a world spec before compiling).
    """
    robot = mujoco.MjSpec.from_file(str(p3at_mj.ROBOT_XML))
    fields = (
        "timestep",
        "integrator",
        "cone",
        "impratio",
        "tolerance",
        "jacobian",
        "solver",
        "disableflags",
    )
    for field in fields:
        setattr(spec.option, field, getattr(robot.option, field))


def set_ray_period(model: mujoco.MjModel, control_period: float, prefix: str = "") -> None:
    """Cast the rays once per control period (see the module docstring).

    Args:
        model: A compiled model holding the robot; modified in place.
        control_period: Seconds between control steps; a whole number of timesteps.
        prefix: Name prefix the robot's elements carry in ``model``.

    Raises:
        ValueError: ``control_period`` is not a positive multiple of the timestep.
    """
    dt = float(model.opt.timestep)
    steps = control_period / dt
    if control_period <= 0 or abs(steps - round(steps)) > 1e-6:
        raise ValueError(
            f"control_period {control_period} s is not a positive multiple of the timestep {dt} s"
        )
    for sensor in RobotIds.from_model(model, prefix).periodic_sensors:
        # The phase only matters at mj_resetData; refresh_rays re-phases with half a step margin.
        model.sensor_interval[sensor] = (control_period, -1.5 * dt if steps > 1 else 0.0)


def _history(model: mujoco.MjModel, data: mujoco.MjData, sensor: int) -> NDArray[np.float64]:
    """The sensor's current reading repeated over its history, shaped for mj_initSensorHistory."""
    adr, dim = model.sensor_adr[sensor], model.sensor_dim[sensor]
    return np.tile(data.sensordata[adr : adr + dim], (int(model.sensor_history[sensor][0]), 1))


def refresh_rays(model: mujoco.MjModel, data: mujoco.MjData, ids: RobotIds | None = None) -> None:
    """Cast the rays now (``mj_forward``) and phase them to the end of each control period.

    Call after every reset. Afterwards ``data.sensordata`` holds the rays of the current pose and
    the next cast happens in the last of the ``n_substeps`` physics steps of the control step.

    Args:
        model: A compiled model holding the robot.
        data: Its data, just reset; ``mj_forward`` is run on it.
        ids: The robot's ids in ``model`` (looked up when not given).
    """
    if ids is None:
        ids = RobotIds.from_model(model)
    dt = float(model.opt.timestep)
    for sensor in ids.periodic_sensors:
        period = float(model.sensor_interval[sensor][0])
        if model.sensor_history[sensor][0] > 0 and period > 0:
            # Last cast "one period ago": due now.
            values = _history(model, data, sensor)
            mujoco.mj_initSensorHistory(model, data, sensor, None, values, data.time - period)
    mujoco.mj_forward(model, data)
    for sensor in ids.periodic_sensors:
        period = float(model.sensor_interval[sensor][0])
        if model.sensor_history[sensor][0] > 0 and period > 0:
            values = _history(model, data, sensor)
            # Next cast at time + period - 1.5 dt: the first step at or after it is the last
            # substep; the half-step margin absorbs the rounding of data.time.
            phase = data.time - 1.5 * dt if period > dt else data.time
            mujoco.mj_initSensorHistory(model, data, sensor, None, values, phase)


def steering_to_omega(v: float, delta: float, d: float) -> float:
    """Yaw rate of a steering command (the paper's eq. 2): ``v * tan(delta) / d``.

    Args:
        v: Forward speed (m/s).
        delta: Steering angle (rad).
        d: Wheelbase-like length of the kinematic model (m).

    Returns:
        The yaw rate (rad/s).
    """
    return v * math.tan(delta) / d


class DifferentialDrive:
    """Maps a body twist ``(v, omega)`` to the four wheel speeds of the skid-steer P3-AT.

    Skid-steering drags the wheels sideways in a turn, so the robot yaws slower than
    ``(v_r - v_l) / track``, and the wheels' velocity servos give way under the scrub torque. By
    default the drive inverts the steady-turn model of :mod:`p3at_mj.skid` (Coulomb contacts
    regularised over :data:`SLIP_SCALE`, the chassis' inertia and load transfer, the servos'
    gain): it sends the wheel speeds whose steady turn has the commanded forward speed and yaw
    rate. With ``chi`` given (or a robot without contacts) it commands
    ``v_r - v_l = chi * track * omega`` instead. Commands beyond ``max_speed`` /
    ``max_yaw_rate`` are clipped first; wheel speeds beyond ``max_wheel_speed`` are then scaled
    down, so the turn radius ``v / omega`` is kept. The model is solved iteratively once for each
    new ``(v, omega)`` (then memoised): right for a fixed action set such as the env's; a
    controller that sends a new twist every step may prefer the constant ``chi``'s formula.

    The model's actuators allow 1.2 m/s rim speed (enough for the paper's 0.8 m/s plus turning).
    ``DifferentialDrive(robot, max_speed=0.7, max_yaw_rate=math.radians(140))`` models the real
    robot's limits (0.7 m/s, 140 deg/s).

    Args:
        robot: The robot's dimensions.
        chi: A constant effective track-width factor (1 disables the compensation); None: the
            model's feed-forward where ``robot.contacts`` is set, else ``robot.chi``.
        max_wheel_speed: Wheel speed limit (rad/s); the actuator limit ``robot.max_wheel_speed``
            by default. Must not exceed it.
        max_speed: Clip ``|v|`` to this (m/s); no clip by default.
        max_yaw_rate: Clip ``|omega|`` to this (rad/s); no clip by default.

    Raises:
        ValueError: A limit is not positive, or ``max_wheel_speed`` exceeds the actuator limit.
    """

    def __init__(
        self,
        robot: RobotParams,
        chi: float | None = None,
        max_wheel_speed: float | None = None,
        max_speed: float | None = None,
        max_yaw_rate: float | None = None,
    ) -> None:
        self.robot = robot
        self.model = robot.contacts if chi is None else None
        """The skid-steer model the drive inverts, or None for the constant ``chi``."""
        self.chi = float(robot.chi if chi is None else chi)
        limit = robot.max_wheel_speed if max_wheel_speed is None else float(max_wheel_speed)
        if limit <= 0 or limit > robot.max_wheel_speed * (1 + 1e-9):
            raise ValueError(
                f"max_wheel_speed must be in (0, {robot.max_wheel_speed:.4g}] rad/s, got {limit}"
            )
        for name, value in (
            ("chi", self.chi),
            ("max_speed", max_speed),
            ("max_yaw_rate", max_yaw_rate),
        ):
            if value is not None and value <= 0:
                raise ValueError(f"{name} must be positive, got {value}")
        self.max_wheel_speed = limit
        self.max_speed = max_speed
        self.max_yaw_rate = max_yaw_rate

    def wheel_speeds(self, v: float, omega: float) -> NDArray[np.float64]:
        """Wheel angular speeds for a forward speed and yaw rate.

        Args:
            v: Forward speed (m/s).
            omega: Yaw rate (rad/s, positive = counter-clockwise = left turn).

        Returns:
            Four wheel speeds (rad/s) in actuator order (fl, fr, rl, rr), ready for ``data.ctrl``.

        Raises:
            InputError: The skid-steer model finds no wheel speeds within the limit that hold
                this turn (a speed or steering angle beyond what the robot can drive).
        """
        if self.max_speed is not None:
            v = min(max(v, -self.max_speed), self.max_speed)
        if self.max_yaw_rate is not None:
            omega = min(max(omega, -self.max_yaw_rate), self.max_yaw_rate)
        if self.model is not None:
            try:
                return skid.wheel_commands(self.model, v, omega, limit=self.max_wheel_speed)
            except ValueError as exc:
                raise InputError(
                    f"the robot cannot drive {v:.3g} m/s at {math.degrees(omega):.3g} deg/s "
                    f"with its wheels at most {self.max_wheel_speed:.4g} rad/s ({exc}): lower the "
                    "speed or the steering angle"
                ) from None
        half = 0.5 * self.chi * self.robot.track * omega
        left = (v - half) / self.robot.wheel_radius
        right = (v + half) / self.robot.wheel_radius
        peak = max(abs(left), abs(right))
        if peak > self.max_wheel_speed:
            scale = self.max_wheel_speed / peak
            left *= scale
            right *= scale
        return np.array([left, right, left, right], dtype=np.float64)

    def twist(self, wheel_speeds: NDArray[np.float64]) -> tuple[float, float]:
        """The body twist the drive expects from four wheel speeds (inverse of wheel_speeds).

        Args:
            wheel_speeds: Wheel angular speeds (rad/s), actuator order.

        Returns:
            ``(v, omega)``: forward speed (m/s) and yaw rate (rad/s).
        """
        w = np.asarray(wheel_speeds, dtype=np.float64)
        if self.model is not None:
            if np.ptp(w[0::2]) == 0 and np.ptp(w[1::2]) == 0 and w[0] == w[1]:
                return float(w[0] * self.robot.wheel_radius), 0.0
            turn = skid.servo_turn(self.model, w)
            return turn.u, turn.omega
        left = 0.5 * (w[0] + w[2]) * self.robot.wheel_radius
        right = 0.5 * (w[1] + w[3]) * self.robot.wheel_radius
        return 0.5 * (left + right), (right - left) / (self.chi * self.robot.track)
