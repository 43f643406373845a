"""Tests for assets/p3at.xml, assets/scene.xml and p3at_mj/robot.py."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

import p3at_mj
from p3at_mj import robot, skid
from p3at_mj.errors import InputError
from p3at_mj.robot import (
    CHI,
    DifferentialDrive,
    RobotIds,
    RobotParams,
    load_robot_model,
    load_scene_model,
    refresh_rays,
    set_ray_period,
    steering_to_omega,
)


@pytest.fixture(scope="module")
def scene() -> mujoco.MjModel:
    return load_scene_model()


@pytest.fixture(scope="module")
def params(scene: mujoco.MjModel) -> RobotParams:
    return RobotParams.from_model(scene)


def drive_constant(model, ctrl, duration=2.5, settle=1.2):
    """Constant wheel speeds; mean (forward speed, yaw rate, rim_l, rim_r, 4-wheel fraction)."""
    ids = RobotIds.from_model(model)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, ids.home_key)
    data.ctrl[list(ids.actuators)] = ctrl
    r = RobotParams.from_model(model).wheel_radius
    wheels = set(ids.wheel_geoms)
    rows = []
    for k in range(round(duration / model.opt.timestep)):
        mujoco.mj_step(model, data)
        if k * model.opt.timestep < settle:
            continue
        touching = {g for i in range(data.ncon) for g in data.contact.geom[i] if g in wheels}
        heading = math.atan2(data.xmat[ids.base_body][3], data.xmat[ids.base_body][0])
        v = math.cos(heading) * data.qvel[0] + math.sin(heading) * data.qvel[1]
        w = data.qvel[list(ids.wheel_dofs)]
        rows.append(
            (v, data.qvel[5], (w[0] + w[2]) * r / 2, (w[1] + w[3]) * r / 2, len(touching) == 4)
        )
    assert sum(w.number for w in data.warning) == 0
    return np.mean(rows, axis=0)


# --- the model -------------------------------------------------------------------------------


def test_models_compile_and_paths():
    assert p3at_mj.ROBOT_XML.is_file() and p3at_mj.SCENE_XML.is_file()
    robot_model = load_robot_model()
    scene_model = load_scene_model()
    assert robot_model.nu == scene_model.nu == 4
    assert scene_model.ngeom > robot_model.ngeom


def test_names_and_counts(scene):
    ids = RobotIds.from_model(scene)
    assert scene.body(ids.base_body).name == "base_link"
    assert scene.jnt_type[scene.joint("root").id] == mujoco.mjtJoint.mjJNT_FREE
    assert scene.joint("root").id == scene.body("base_link").jntadr[0]
    assert scene.geom(ids.chassis_geom).name == "chassis"
    for j in robot.WHEEL_JOINTS:
        assert scene.jnt_type[scene.joint(j).id] == mujoco.mjtJoint.mjJNT_HINGE
    assert [scene.actuator(i).name for i in range(scene.nu)] == list(robot.WHEEL_JOINTS)
    for i in range(scene.nu):
        assert scene.actuator_trnid[i, 0] == scene.joint(robot.WHEEL_JOINTS[i]).id
    assert scene.body("lidar").id >= 0 and scene.site("lidar").id >= 0
    ray_sensors = [
        i
        for i in range(scene.nsensor)
        if scene.sensor_type[i] == mujoco.mjtSensor.mjSENS_RANGEFINDER
    ]
    assert [scene.sensor(i).name for i in ray_sensors] == [f"range_{i}" for i in range(9)]
    for i, s in enumerate(ray_sensors):
        assert scene.sensor_objid[s] == scene.site(f"ray_{i}").id
        assert scene.sensor_cutoff[s] == 10.0
    assert scene.site("imu").id >= 0
    assert ids.accel_adr >= 0 and ids.gyro_adr >= 0
    assert scene.key("home").id == ids.home_key >= 0


def test_ray_angles(params):
    expected = np.radians(np.linspace(-90.0, 90.0, 9))
    np.testing.assert_allclose(params.ray_angles, expected, atol=1e-6)
    assert params.ray_range == 10.0


def test_ray_sites_are_horizontal(scene):
    data = mujoco.MjData(scene)
    mujoco.mj_resetDataKeyframe(scene, data, scene.key("home").id)
    mujoco.mj_forward(scene, data)
    for i in range(9):
        z_axis = data.site(f"ray_{i}").xmat.reshape(3, 3)[:, 2]
        assert abs(z_axis[2]) < 1e-6
        np.testing.assert_allclose(data.site(f"ray_{i}").xpos, data.site("lidar").xpos)


def test_dimensions_match_sources(params):
    # assets/README.md: MobileRobots pioneer3at.urdf.xacro, Adept / Webots P3-AT datasheet.
    assert params.wheel_radius == pytest.approx(0.111)
    assert params.track == pytest.approx(0.394)
    assert params.wheelbase == pytest.approx(0.269)
    assert (params.body_length, params.body_width, params.body_height) == pytest.approx(
        (0.508, 0.497, 0.277)
    )
    assert params.half_width == pytest.approx(0.2485)
    assert params.mass == pytest.approx(12.0)
    assert params.lidar_height == pytest.approx(0.33, abs=0.01)
    assert params.lidar_height > params.body_height
    assert params.lidar_height < 0.6  # obstacles in the worlds are 0.6 m tall
    assert params.max_rim_speed == pytest.approx(1.2, abs=0.005)
    assert params.chi == CHI


def test_rays_do_not_hit_the_robot(scene):
    data = mujoco.MjData(scene)
    mujoco.mj_resetDataKeyframe(scene, data, scene.key("home").id)
    refresh_rays(scene, data)
    ids = RobotIds.from_model(scene)
    np.testing.assert_array_equal(data.sensordata[list(ids.ray_adr)], -1.0)


def test_rays_measure_a_wall_once_per_control_period():
    spec = mujoco.MjSpec.from_file(str(p3at_mj.SCENE_XML))
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.05, 5, 0.3], pos=[3, 0, 0.3])
    model = spec.compile()
    n_substeps = 20
    set_ray_period(model, n_substeps * model.opt.timestep)
    ids = RobotIds.from_model(model)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, ids.home_key)
    refresh_rays(model, data, ids)
    front = ids.ray_adr[4]
    assert data.sensordata[front] == pytest.approx(2.95, abs=1e-3)
    assert data.sensordata[ids.ray_adr[0]] == -1.0
    data.ctrl[:] = 0.5 / 0.111
    for _ in range(30):
        before = data.sensordata[front]
        changes = []
        for _ in range(n_substeps):
            mujoco.mj_step(model, data)
            changes.append(data.sensordata[front] != before)
            before = data.sensordata[front]
        assert changes == [False] * (n_substeps - 1) + [True]
    # The reading is from the start of the last substep: within one step of travel.
    true_range = 3.0 - 0.05 - data.site("lidar").xpos[0]
    assert data.sensordata[front] == pytest.approx(true_range, abs=0.5 * model.opt.timestep + 1e-3)


def test_set_ray_period_rejects_fractional_steps(scene):
    model = load_scene_model()
    with pytest.raises(ValueError):
        set_ray_period(model, 0.0123)
    set_ray_period(model, 0.05)
    assert model.sensor_interval[model.sensor("range_0").id][0] == pytest.approx(0.05)


def test_options_copied_into_a_parent_spec():
    parent = mujoco.MjSpec()
    robot.copy_physics_options(parent)
    model = load_robot_model()
    assert parent.option.timestep == model.opt.timestep
    assert parent.option.integrator == model.opt.integrator
    assert parent.option.cone == model.opt.cone
    assert parent.option.tolerance == model.opt.tolerance


def test_solver_tolerance_is_the_cheaper_one():
    # The dynamics of the -v1 envs: the constraint solver stops at 1e-5, not MuJoCo's 1e-8.
    assert load_robot_model().opt.tolerance == pytest.approx(1e-5)
    assert load_scene_model().opt.tolerance == pytest.approx(1e-5)


# --- the drive -------------------------------------------------------------------------------


def test_wheel_speeds_known_commands(params):
    drive = DifferentialDrive(params, chi=1.5)
    r, b = params.wheel_radius, params.track
    np.testing.assert_allclose(drive.wheel_speeds(0.5, 0.0), np.full(4, 0.5 / r))
    w = drive.wheel_speeds(0.0, 1.0)
    half = 0.5 * 1.5 * b / r
    np.testing.assert_allclose(w, [-half, half, -half, half])
    w = drive.wheel_speeds(0.3, -0.5)
    assert w[0] == w[2] > w[1] == w[3]  # a right turn: left wheels faster
    assert drive.twist(w) == pytest.approx((0.3, -0.5))
    plain = DifferentialDrive(params, chi=1.0)
    assert plain.wheel_speeds(0.0, 1.0)[1] == pytest.approx(0.5 * b / r)


def test_saturation_keeps_the_turn(params):
    drive = DifferentialDrive(params)
    v, omega = 1.0, 2.0
    w = drive.wheel_speeds(v, omega)
    assert np.max(np.abs(w)) == pytest.approx(params.max_wheel_speed)
    v_out, omega_out = drive.twist(w)
    assert v_out / omega_out == pytest.approx(v / omega)
    assert v_out < v
    # Spin at full rate saturates symmetric wheels, still a pure spin.
    w = drive.wheel_speeds(0.0, 50.0)
    assert w[1] == pytest.approx(params.max_wheel_speed)
    assert w[0] == pytest.approx(-params.max_wheel_speed)
    slow = DifferentialDrive(params, max_wheel_speed=5.0)
    assert np.max(np.abs(slow.wheel_speeds(1.0, 0.0))) == pytest.approx(5.0)


def test_real_robot_limits(params):
    drive = DifferentialDrive(params, max_speed=0.7, max_yaw_rate=math.radians(140))
    assert drive.twist(drive.wheel_speeds(2.0, 0.0))[0] == pytest.approx(0.7)
    assert drive.twist(drive.wheel_speeds(0.0, 10.0))[1] == pytest.approx(math.radians(140))
    assert drive.twist(drive.wheel_speeds(-2.0, 0.0))[0] == pytest.approx(-0.7)


def test_a_turn_the_wheels_cannot_hold_is_an_input_error(params):
    drive = DifferentialDrive(params)
    fast = params.max_wheel_speed * params.wheel_radius
    omega = steering_to_omega(fast, math.radians(60), params.wheelbase)
    with pytest.raises(InputError, match="cannot drive"):
        drive.wheel_speeds(fast, omega)


def test_drive_rejects_bad_limits(params):
    with pytest.raises(ValueError):
        DifferentialDrive(params, max_wheel_speed=params.max_wheel_speed * 1.5)
    with pytest.raises(ValueError):
        DifferentialDrive(params, chi=0.0)
    with pytest.raises(ValueError):
        DifferentialDrive(params, max_speed=-1.0)


def test_steering_to_omega():
    assert steering_to_omega(0.5, 0.0, 0.3) == 0.0
    assert steering_to_omega(0.8, math.radians(45), 0.4) == pytest.approx(2.0)
    assert steering_to_omega(0.8, -math.radians(30), 0.4) == pytest.approx(
        -0.8 * math.tan(math.radians(30)) / 0.4
    )


# --- the physics -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("v_left", "v_right"),
    [(-0.4, 0.4), (0.3, 0.7), (0.11, 0.89), (0.0, 0.6)],
    ids=["spin", "arc_R0.5", "arc_R0.25", "one_side_stopped"],
)
def test_chi_like_the_real_p3at(scene, params, v_left, v_right):
    ctrl = np.array([v_left, v_right, v_left, v_right]) / params.wheel_radius
    _, yaw_rate, rim_l, rim_r, four = drive_constant(scene, ctrl)
    chi = (rim_r - rim_l) / params.track / yaw_rate
    assert 1.4 <= chi <= 1.6
    assert four >= 0.95


def test_straight_driving(scene, params):
    v, yaw_rate, *_ = drive_constant(scene, np.full(4, 0.7 / params.wheel_radius))
    assert v == pytest.approx(0.7, rel=0.005)  # the wheels roll on their 0.111 m radius
    assert abs(yaw_rate) < 1e-3


@pytest.mark.parametrize(("v", "omega"), [(0.0, 1.0), (0.5, 1.0), (0.8, 0.5), (0.2, -1.5)])
def test_drive_reaches_commanded_yaw_rate(scene, params, v, omega):
    drive = DifferentialDrive(params)
    v_out, yaw_rate, *_ = drive_constant(scene, drive.wheel_speeds(v, omega))
    assert yaw_rate == pytest.approx(omega, rel=0.05)
    assert v_out == pytest.approx(v, abs=0.05 * max(v, 0.1))


def test_random_driving_no_nan_or_warnings(scene, params):
    rng = np.random.default_rng(1)
    drive = DifferentialDrive(params)
    ids = RobotIds.from_model(scene)
    data = mujoco.MjData(scene)
    mujoco.mj_resetDataKeyframe(scene, data, ids.home_key)
    refresh_rays(scene, data, ids)
    substeps = round(0.1 / scene.opt.timestep)
    for _ in range(300):  # 30 s
        data.ctrl[:] = drive.wheel_speeds(rng.uniform(-0.3, 1.0), rng.uniform(-3.0, 3.0))
        for _ in range(substeps):
            mujoco.mj_step(scene, data)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
    assert sum(w.number for w in data.warning) == 0
    assert data.xmat[ids.base_body][8] > 0.99  # still upright
    assert abs(data.qpos[2] - scene.key("home").qpos[2]) < 0.01


# --- the skid-steer model (p3at_mj/skid.py) ---------------------------------------------------


@pytest.fixture(scope="module")
def contacts(scene):
    return skid.robot_contacts(scene, RobotIds.from_model(scene).wheel_geoms)


def test_contacts_read_from_the_model(contacts, params):
    assert contacts.track == pytest.approx(params.track)
    assert contacts.wheelbase == pytest.approx(params.wheelbase)
    assert contacts.mass == pytest.approx(params.mass)
    assert contacts.mu == pytest.approx(0.9)
    assert contacts.radius == pytest.approx(params.wheel_radius)
    assert 0.1 < contacts.com_height < 0.2


@pytest.mark.parametrize("lam_kin", [0.0, 0.5, 1.0, 3.0, 7.0])
def test_quasi_static_chi_is_one_plus_l_over_b_squared(contacts, lam_kin):
    # Equal loads, no inertia: chi = 1 + (L/B)^2 at every radius, whatever the speed.
    speed = 0.4
    half = speed if lam_kin == 0 else speed / lam_kin
    vl, vr = lam_kin * half - half, lam_kin * half + half
    turn = skid.steady_turn(contacts, vl, vr, inertia=False)
    expected = 1 + (contacts.wheelbase / contacts.track) ** 2
    assert skid.chi_of(contacts, vl, vr, turn.omega) == pytest.approx(expected, abs=1e-6)
    # The forces balance: no net force or yaw moment.
    assert abs(turn.fx.sum()) < 1e-6


def test_inertia_lowers_chi_at_speed(contacts):
    slow = skid.steady_turn(contacts, 0.003, 0.297)
    fast = skid.steady_turn(contacts, 0.011, 0.989)
    assert skid.chi_of(contacts, 0.011, 0.989, fast.omega) < skid.chi_of(
        contacts, 0.003, 0.297, slow.omega
    )
    assert fast.v < 0  # the chassis slides out of the turn (left turn: towards -y)


def test_wheel_commands_invert_the_servo_turn(contacts):
    for v, omega in [(0.5, 1.0), (0.0, 2.0), (0.3, -0.6)]:
        commands = skid.wheel_commands(contacts, v, omega)
        turn = skid.servo_turn(contacts, commands)
        assert (turn.u, turn.omega) == pytest.approx((v, omega), abs=1e-6)


@pytest.mark.parametrize(
    ("v_left", "v_right"), [(-0.5, 0.5), (0.011, 0.989), (0.237, 0.363)], ids=["spin", "l1.5", "l7"]
)
def test_encoder_chi_within_one_percent_of_the_rigid_coulomb_model(
    scene, contacts, v_left, v_right
):
    ctrl = np.array([v_left, v_right, v_left, v_right]) / contacts.radius
    _, yaw_rate, rim_l, rim_r, four = drive_constant(scene, ctrl)
    chi = (rim_r - rim_l) / contacts.track / yaw_rate
    theory = skid.chi_of(contacts, rim_l, rim_r, skid.steady_turn(contacts, rim_l, rim_r).omega)
    assert chi == pytest.approx(theory, rel=0.01)
    assert four >= 0.95


@pytest.mark.parametrize("speed", [0.3, 0.8])
def test_env_actions_turn_at_their_commanded_yaw_rate(scene, params, speed):
    drive = DifferentialDrive(params)
    for deg in (30.0, -45.0):
        ctrl = drive.wheel_speeds(
            speed, steering_to_omega(speed, math.radians(deg), params.wheelbase)
        )
        _, omega_cmd = drive.twist(ctrl)
        _, yaw_rate, *_ = drive_constant(scene, ctrl)
        assert yaw_rate == pytest.approx(omega_cmd, rel=0.02)


def test_laterally_soft_tyre_lowers_chi_on_wide_arcs_only(contacts):
    soft = dataclasses.replace(contacts, slip_scale=0.001, lateral_slip_scale=0.03)

    def chi(c, vl, vr):
        return skid.chi_of(c, vl, vr, skid.steady_turn(c, vl, vr, inertia=False).omega)

    spin = chi(soft, -0.5, 0.5)
    wide = chi(soft, 0.395, 0.605)
    assert spin == pytest.approx(chi(contacts, -0.5, 0.5), abs=0.01)
    assert wide < spin - 0.03  # falls towards the measured robot's 1.41 at lambda 7
