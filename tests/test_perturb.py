import dataclasses
import math

import mujoco
import numpy as np
import pytest
from test_continuous import open_world

from p3at_mj import skid
from p3at_mj.env import NavEnv
from p3at_mj.errors import InputError
from p3at_mj.perturb import Perturbation
from p3at_mj.scene import SHARED_MODELS

TURN = 3  # +45 degrees: a sharp turn, where the servos hold the most scrub torque


def drive(env: NavEnv, action: int, steps: int, seed: int = 0) -> list[bytes]:
    env.reset(seed=seed)
    return [env.step(action)[0].tobytes() + bytes(env.data.qpos) for _ in range(steps)]


def servo_lag(env: NavEnv, perturbation: Perturbation | None) -> float:
    """How far the wheels fall behind their commands in the steady turn (rad/s, summed)."""
    env.perturbation = perturbation
    env.reset(seed=0)
    for _ in range(20):
        env.step(TURN)
    wheels = env.data.qvel[list(env.ids.wheel_dofs)]
    return float(np.abs(env._ctrl[TURN] - wheels).sum())


def theory_lag(env: NavEnv, **changes: float) -> float:
    """The same from the steady-turn model of :mod:`p3at_mj.skid` with changed contacts."""
    contacts = env.robot.contacts
    assert contacts is not None
    changed = dataclasses.replace(contacts, **changes)
    commands = env._ctrl[TURN]
    turn = skid.servo_turn(changed, commands)
    return float(np.abs(commands - turn.rims / changed.radius).sum())


@pytest.fixture(scope="module")
def env():
    e = NavEnv(world=open_world(), perturbation=Perturbation())
    yield e
    e.close()


def test_no_perturbation_leaves_the_env_bit_for_bit():
    plain = NavEnv(world=open_world())
    nominal = NavEnv(world=open_world(), perturbation=Perturbation())
    assert drive(plain, TURN, 40) == drive(nominal, TURN, 40)
    plain.close()
    nominal.close()


def test_an_env_with_a_perturbation_keeps_its_models_to_itself(env):
    assert env._models is not SHARED_MODELS
    assert NavEnv(world=open_world())._models is SHARED_MODELS


def test_a_perturbation_given_later_to_an_env_sharing_its_models_is_refused():
    plain = NavEnv(world=open_world())
    plain.reset(seed=0)
    compiled = plain.model.geom_friction.copy()
    plain.perturbation = Perturbation()  # the nominal one changes nothing: allowed
    plain.reset(seed=0)
    plain.perturbation = Perturbation(friction_scale=0.6)
    with pytest.raises(InputError, match="shares its compiled worlds"):
        plain.reset(seed=0)
    assert np.array_equal(plain.model.geom_friction, compiled)  # the shared model untouched
    plain.close()
    own = NavEnv(world=open_world(), model_cache="private")
    own.perturbation = Perturbation(friction_scale=0.6)
    own.reset(seed=0)
    assert not np.array_equal(own.model.geom_friction, compiled)
    own.close()


@pytest.mark.parametrize(
    ("field", "scale", "theory"),
    [
        ("friction_scale", 0.6, "mu"),
        ("friction_scale", 1.4, "mu"),
        ("mass_scale", 1.25, "mass"),
        ("mass_scale", 0.75, "mass"),
        ("motor_gain_scale", 0.8, "kv"),
        ("motor_gain_scale", 1.2, "kv"),
    ],
)
def test_a_physics_change_changes_the_drive_as_the_skid_model_says(env, field, scale, theory):
    """In a turn the wheels scrub sideways with a torque that scales with mu and the load, and the
    velocity servos give way by torque / kv: more friction, more mass or a softer servo leaves the
    wheels further behind their commands, by the factor the steady-turn model gives."""
    predicted = theory_lag(env, **{theory: getattr(env.robot.contacts, theory) * scale})
    predicted_ratio = predicted / theory_lag(env)
    simulated_ratio = servo_lag(env, Perturbation(**{field: scale})) / servo_lag(env, None)
    assert abs(predicted_ratio - 1) > 0.15
    assert simulated_ratio == pytest.approx(predicted_ratio, rel=0.05)


def test_less_friction_turns_faster_at_the_same_commands(env):
    """Less scrub torque, less give: the turn the drive asks for is overshot (the drive does not
    know the floor changed)."""
    rates = []
    for p in (Perturbation(friction_scale=0.6), None, Perturbation(friction_scale=1.4)):
        env.perturbation = p
        env.reset(seed=0)
        for _ in range(15):
            env.step(TURN)
        yaw0 = env.pose[2]
        for _ in range(5):
            env.step(TURN)
        rates.append(((env.pose[2] - yaw0 + math.pi) % (2 * math.pi) - math.pi) / (5 * env.dt))
    assert rates[0] > rates[1] > rates[2] > 0


def test_motor_gain_and_mass_leave_a_straight_line_alone(env):
    """Straight ahead the servos hold no scrub torque: the steady speed is the commanded one."""
    speeds = []
    for p in (None, Perturbation(motor_gain_scale=0.8), Perturbation(mass_scale=1.25)):
        env.perturbation = p
        env.reset(seed=0)
        for _ in range(20):
            env.step(0)
        x0 = env.pose[0]
        for _ in range(5):
            env.step(0)
        speeds.append((env.pose[0] - x0) / (5 * env.dt))
    assert speeds == pytest.approx([env.speed] * 3, rel=0.02)


def test_the_model_fields_change_and_reset_restores_them(env):
    env.perturbation = None
    env.reset(seed=0)
    nominal = {
        name: getattr(env.model, name).copy()
        for name in ("geom_friction", "body_mass", "actuator_gainprm", "actuator_biasprm")
    }
    mass = float(env.model.body_subtreemass[env.ids.base_body])
    env.perturbation = Perturbation(friction_scale=0.5, mass_scale=2.0, motor_gain_scale=1.5)
    env.reset(seed=0)
    assert np.allclose(env.model.geom_friction[:, 0], 0.5 * nominal["geom_friction"][:, 0])
    assert float(env.model.body_subtreemass[env.ids.base_body]) == pytest.approx(2 * mass)
    a = env.ids.actuators[0]
    assert env.model.actuator_gainprm[a, 0] == pytest.approx(
        1.5 * nominal["actuator_gainprm"][a, 0]
    )
    assert env.model.actuator_biasprm[a, 2] == -env.model.actuator_gainprm[a, 0]
    env.perturbation = None
    env.reset(seed=0)
    for name, values in nominal.items():
        assert np.array_equal(getattr(env.model, name), values), name
    assert float(env.model.body_subtreemass[env.ids.base_body]) == mass


def test_an_episode_after_a_perturbed_one_drives_as_a_fresh_env():
    fresh = NavEnv(world=open_world())
    expected = drive(fresh, TURN, 30)
    fresh.close()
    e = NavEnv(world=open_world(), perturbation=Perturbation(friction_scale=0.6, mass_scale=1.25))
    perturbed = drive(e, TURN, 30)
    e.perturbation = Perturbation(motor_gain_scale=1.2, mount_yaw_deg=3.0)
    assert drive(e, TURN, 30) != perturbed
    e.perturbation = None
    assert drive(e, TURN, 30) == expected
    e.close()


def test_mount_yaw_turns_every_ray_to_the_left(env):
    env.perturbation = Perturbation(mount_yaw_deg=4.0)
    env.reset(seed=0)
    for site, nominal_angle in zip(env.ids.ray_sites, env.ray_angles, strict=True):
        z = env.data.site_xmat[site].reshape(3, 3)[:, 2]
        angle = math.atan2(z[1], z[0]) - env.pose[2]
        turned = (angle - nominal_angle + math.pi) % (2 * math.pi) - math.pi
        assert math.degrees(turned) == pytest.approx(4.0, abs=1e-6)
    env.perturbation = None
    env.reset(seed=0)
    z = env.data.site_xmat[env.ids.ray_sites[4]].reshape(3, 3)[:, 2]
    assert math.atan2(z[1], z[0]) - env.pose[2] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize(
    ("changes", "named"),
    [
        ({"friction_scale": 0.0}, "friction_scale must be positive"),
        ({"mass_scale": -1.0}, "mass_scale must be positive"),
        ({"motor_gain_scale": math.nan}, "motor_gain_scale must be positive"),
        ({"mount_yaw_deg": math.inf}, "mount_yaw_deg must be finite"),
    ],
)
def test_bad_perturbations_are_refused_naming_the_field(changes, named):
    with pytest.raises(InputError, match=named):
        Perturbation(**changes)


def test_set_const_runs_only_for_a_mass_change(env, monkeypatch):
    calls = []
    monkeypatch.setattr(mujoco, "mj_setConst", lambda m, d: calls.append(1))
    env.perturbation = Perturbation(friction_scale=0.8, mount_yaw_deg=1.0)
    env.reset(seed=0)
    env.perturbation = None
    env.reset(seed=0)
    assert calls == []
