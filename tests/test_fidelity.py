"""Tests for p3at_mj/fidelity/: the checks, the kinematic fits, the card and `p3at fidelity`."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

import p3at_mj
from p3at_mj import cli, skid
from p3at_mj.fidelity import card, checks, drive, kinematics
from p3at_mj.fidelity.cli import card as build_card
from p3at_mj.robot import RobotIds, load_scene_model

TRACK = 0.394


@pytest.fixture(scope="module")
def scene() -> mujoco.MjModel:
    return load_scene_model()


def artefact_model() -> mujoco.MjModel:
    """The robot with a friction pyramid and its friction directions tilted out of the floor.

    MuJoCo builds a contact's friction directions from its normal, so tilting the floor by 2 deg
    about x tilts them; with ``cone="pyramidal"`` the friction limit depends on the direction of
    slip in that world-fixed frame.
    """
    spec = mujoco.MjSpec.from_file(str(p3at_mj.SCENE_XML))
    spec.option.cone = mujoco.mjtCone.mjCONE_PYRAMIDAL
    floor = next(g for g in spec.geoms if g.name == "floor")
    tilt = math.radians(2.0)
    floor.quat = [math.cos(tilt / 2), math.sin(tilt / 2), 0.0, 0.0]
    return spec.compile()


def by_check(section: card.Section) -> dict[str, card.Row]:
    return {row.check: row for row in section.rows}


# --- the checks can fail -----------------------------------------------------------------------


def test_spin_rows_pass_on_the_robot(scene):
    rows = by_check(checks.spin_section(scene, fast=True))
    assert [r.verdict for r in rows.values()] == ["pass", "pass", "pass"]


def test_heading_and_drift_rows_fail_on_a_pyramidal_tilted_model():
    rows = by_check(checks.spin_section(artefact_model(), fast=True))
    assert rows["spin yaw rate against world heading 0-45 deg"].verdict == "fail"
    assert rows["spin-centre drift per revolution"].verdict == "fail"


def test_heading_profile_folds_into_0_45_degrees():
    heading = np.radians(np.arange(0.0, 720.0, 0.5))
    rate = 1.0 + 0.1 * np.cos(np.radians(4 * np.degrees(heading)))  # period 90 deg
    centres, means = checks.heading_profile(heading, rate)
    np.testing.assert_allclose(centres, np.arange(2.5, 45.0, 5.0))
    assert np.all(np.diff(means) < 0)  # from the peak at 0 deg to the trough at 45
    flat_centres, flat = checks.heading_profile(heading, np.full_like(heading, 2.0))
    np.testing.assert_allclose(flat, 2.0)


# --- the measurements --------------------------------------------------------------------------


def test_trace_turns_the_start_pose(scene):
    ctrl = np.zeros(4)
    run = drive.trace(scene, ctrl, 0.2, start_yaw=math.radians(30), count_contacts=False)
    assert run.heading[-1] == pytest.approx(math.radians(30), abs=1e-4)
    assert run.warnings == 0


def test_chi_case_against_the_rigid_solve(scene):
    contacts = skid.robot_contacts(scene, RobotIds.from_model(scene).wheel_geoms)
    case = drive.chi_case(scene, contacts, 0.3, 0.0, 3.0)
    assert case is not None
    assert case.lam < 0.01
    assert case.quasi_static == pytest.approx(1 + (contacts.wheelbase / contacts.track) ** 2)
    assert abs(case.error) < 0.01
    assert drive.chi_case(scene, contacts, 0.8, 1.5, 3.0) is None  # outer rim above 1.2 m/s


def test_rims_for_reaches_the_ratio():
    vl, vr = drive.rims_for(0.5, 3.0)
    assert (vr + vl) / (vr - vl) == pytest.approx(3.0)
    assert (abs(vl) + abs(vr)) / 2 == pytest.approx(0.5)
    assert drive.rims_for(0.8, 0.7) is None


# --- the kinematic models ----------------------------------------------------------------------


def synthetic_runs(twist):
    rng = np.random.default_rng(0)
    rims = rng.uniform(-0.8, 0.8, size=(40, 2))
    return rims, twist(rims)


def test_ideal_drive_is_exact_on_ideal_wheels():
    rims, twists = synthetic_runs(
        lambda r: np.stack([r.mean(axis=1), 0 * r[:, 0], (r[:, 1] - r[:, 0]) / TRACK], axis=1)
    )
    model = kinematics.IdealDifferentialDrive(TRACK)
    model.fit(rims, twists)
    assert kinematics.twist_error(TRACK, model.predict(rims), twists) < 1e-12


def test_extended_drive_recovers_its_factors():
    a_l, a_r, chi = 0.93, 0.91, 1.47

    def twist(r):
        left, right = a_l * r[:, 0], a_r * r[:, 1]
        return np.stack([(left + right) / 2, 0 * left, (right - left) / (chi * TRACK)], axis=1)

    rims, twists = synthetic_runs(twist)
    model = kinematics.ExtendedDifferentialDrive(TRACK)
    model.fit(rims, twists)
    assert model.chi == pytest.approx(chi, abs=1e-3)
    np.testing.assert_allclose(model.alpha, [a_l, a_r], atol=1e-3)


def test_radius_of_curvature_recovers_wangs_fit():
    truth = kinematics.RadiusOfCurvature(TRACK)
    truth.a, truth.b = drive.WANG
    rims = np.random.default_rng(1).uniform(-0.8, 0.8, size=(40, 2))
    model = kinematics.RadiusOfCurvature(TRACK)
    model.fit(rims, truth.predict(rims))
    assert (model.a, model.b) == pytest.approx(drive.WANG, abs=2e-3)


def test_full_linear_recovers_its_matrix():
    matrix = np.array([[0.5, 0.49], [0.01, -0.02], [-1.7, 1.75]])
    rims, twists = synthetic_runs(lambda r: r @ matrix.T)
    model = kinematics.FullLinear(TRACK)
    model.fit(rims, twists)
    np.testing.assert_allclose(model.matrix, matrix, atol=1e-9)
    assert kinematics.lateral_error(model.predict(rims), twists) < 1e-9


# --- the card ----------------------------------------------------------------------------------


def test_markdown_lays_out_rows_and_reads_back():
    rows = [
        card.Row("a check", "a paper", "within 1 %", "0.5 %", "pass"),
        card.Row("a departure", "a robot", "0.9-0.95", "1.0", "departs", note="by 5 %"),
    ]
    table = card.Table("numbers", ("x", "y"), [("1", "2")])
    text = card.markdown([card.Section(rows, [table])], "intro", ["a reference"])
    assert card.verdicts(text) == {"a check": "pass", "a departure": "departs"}
    assert "- **a departure** (departs): by 5 %" in text
    assert "| 1 | 2 |" in text
    assert card.judged(False) == "fail"
    assert card.judged(False, measured_robot=True) == "departs"


def test_fast_card_regenerated_into_a_temp_folder(tmp_path, scene):
    out = tmp_path / "docs" / "fidelity.md"
    status = cli.main(["fidelity", "--fast", "--out", str(out)])
    text = out.read_text()
    verdicts = card.verdicts(text)
    assert status == (1 if "fail" in verdicts.values() else 0)
    for check in (
        "chi against the rigid four-contact solve, 0.2 m/s, lambda 0-7",
        "chi against the rigid four-contact solve, 0.8 m/s, lambda 0-7",
        "spin yaw rate against world heading 0-45 deg",
        "spin-centre drift per revolution",
        "spin centre against the centre of the wheel contacts",
        "ICRs along arcs at low dynamics, stationary",
        "wheels' ICRs (y_l, y_r) along every arc against the rigid four-contact solve",
        "kinematic model that best predicts held-out runs",
        "wheel servo step 0-0.5 m/s: rise time (10-90 %)",
        "wheel servo step 0-0.5 m/s: overshoot",
        "wheel servo step 0-0.5 m/s: settling time (2 %)",
    ):
        assert verdicts[check] == "pass", check
    # Measured on the real robot, and the model knowingly does not reach them.
    assert verdicts["chi on wide arcs (lambda 7), 0.2-0.8 m/s"] == "departs"
    assert verdicts["side-speed factors on straights (v_x / commanded)"] == "departs"
    assert "chassis ICR (x: the side-slip) along every arc against the rigid solve" in verdicts
    # The detail table holds what a fresh measurement gives.
    contacts = skid.robot_contacts(scene, RobotIds.from_model(scene).wheel_geoms)
    spin = drive.chi_case(scene, contacts, 0.2, 0.0, 3.0)
    assert f"| 0.2 | 0.00 | {spin.chi:.4f} | {spin.theory:.4f} |" in text
    assert "solver tolerance 1e-05" in text


def test_cli_rejects_a_folder_as_the_card(tmp_path, capsys):
    assert cli.main(["fidelity", "--fast", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--out" in err[0] and str(tmp_path) in err[0]


@pytest.mark.slow
def test_full_card_rows(scene):
    text, failed = build_card(scene, fast=False)
    verdicts = card.verdicts(text)
    assert len(verdicts) == 17
    assert set(failed) <= {"chassis ICR (x: the side-slip) along every arc against the rigid solve"}
    assert verdicts["spin yaw rate against world heading 0-45 deg"] == "pass"
