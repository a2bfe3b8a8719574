"""The bundled Barkour vB model against the reference numbers (shared/reference/barkour_vb/FACTS.md)."""

import os
from pathlib import Path

import mujoco
import numpy as np
import pytest

from specloco.robot import RobotModelError, constants as C, load_model, model_info

_SHARED_SCENE = Path(__file__).resolve().parents[3] / "shared" / "reference" / "barkour_vb" / "scene_mjx.xml"
MENAGERIE_SCENE = Path(os.environ.get("SPECLOCO_MENAGERIE_SCENE", _SHARED_SCENE))


@pytest.fixture(scope="module")
def model():
    return load_model()


def test_mass_and_sizes(model):
    info = model_info(model)
    assert abs(info["total_mass_kg"] - 14.50) / 14.50 < 0.02  # reference: 14.496472 kg
    assert info["total_mass_kg"] == pytest.approx(C.TOTAL_MASS, abs=1e-9)
    assert (info["nq"], info["nv"], info["nu"]) == (19, 18, 12)
    assert info["actuator_forcerange"] == [[-18.0, 18.0]] * 12
    assert info["actuator_kp"] == [35.0] * 12
    assert info["foot_radius_m"] == 0.0175
    assert info["foot_friction"] == pytest.approx([0.8, 0.02, 0.01])
    assert abs(info["home_torso_height_m"] - 0.28) <= 0.02
    assert info["leg_length_home_m"] == pytest.approx(0.2718, abs=2e-4)  # reference 0.27179 m
    assert info["sim_dt_s"] == 0.004


def test_names_and_order(model):
    names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, i) for i in range(1, model.njnt)]
    assert tuple(names) == C.JOINT_NAMES
    assert C.JOINT_NAMES[:3] == ("abduction_front_left", "hip_front_left", "knee_front_left")
    assert C.FOOT_GEOMS == ("foot_front_left", "foot_front_right", "foot_hind_left", "foot_hind_right")
    assert C.FOOT_LEG_INDEX == (0, 2, 1, 3)
    np.testing.assert_allclose(model.jnt_range[1:], C.JOINT_RANGE)
    np.testing.assert_allclose(model.actuator_ctrlrange, C.CTRL_RANGE)
    np.testing.assert_allclose(model.dof_damping[6:], 0.5239)
    np.testing.assert_allclose(model.dof_armature[6:], 0.011)


def test_home_contacts_and_standing(model):
    d = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, d, 0)
    mujoco.mj_forward(model, d)
    assert d.qpos[2] == pytest.approx(0.28)
    assert d.ncon == 0  # feet start 0.25 mm above the floor
    for _ in range(500):  # 2 s holding the home pose
        mujoco.mj_step(model, d)
    assert d.qpos[2] >= 0.22  # measured 0.2268 m with kp 35
    assert d.ncon == 4


def test_only_feet_collide(model):
    colliding = np.flatnonzero((model.geom_contype | model.geom_conaffinity) > 0)
    names = {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, int(g)) for g in colliding}
    assert names == set(C.FOOT_GEOMS) | {"floor"}


@pytest.mark.skipif(not MENAGERIE_SCENE.exists(), reason="menagerie reference not present")
def test_menagerie_scene_is_adapted():
    with pytest.warns(UserWarning, match="mesh"):
        m = load_model(MENAGERIE_SCENE)
    assert m.body_mass.sum() == pytest.approx(C.TOTAL_MASS)
    assert m.opt.timestep == 0.004
    np.testing.assert_allclose(m.actuator_gainprm[:, 0], 35.0)
    np.testing.assert_allclose(m.actuator_biasprm[:, :3], [[0, -35, 0]] * 12)


def _settled_height(model: mujoco.MjModel, kp: float) -> float:
    """Torso height after 2 s holding the home pose with position gain ``kp`` (bias matched); edits ``model``."""
    m = model
    m.actuator_gainprm[:, 0] = kp
    m.actuator_biasprm[:, 1] = -kp
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    for _ in range(500):
        mujoco.mj_step(m, d)
    return float(d.qpos[2])


@pytest.mark.skipif(not MENAGERIE_SCENE.exists(), reason="menagerie reference not present")
@pytest.mark.parametrize("kp", [30.0, 35.0, 40.0])
def test_standing_height_matches_menagerie_across_the_dr_gain_range(kp):
    """Where the zero-action stance settles is physics of the reference robot, not of our model: with
    the paper's gains (35 ± 5 under DR) menagerie's own model (meshes stripped) settles at 0.2056 /
    0.2268 / 0.2367 m, so an env drawn at kp ≈ 30 stands below 0.22 m with either model."""
    with pytest.warns(UserWarning, match="mesh"):
        reference = load_model(MENAGERIE_SCENE)
    ours = _settled_height(load_model(), kp)
    assert ours == pytest.approx(_settled_height(reference, kp), abs=1e-3)


def test_bad_path():
    with pytest.raises(RobotModelError, match="not found"):
        load_model("/nonexistent/model.xml")
