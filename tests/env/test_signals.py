"""Each catalogued signal on constructed inputs, with the expected value written out."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest
from mujoco import mjx

from specloco import catalog
from specloco.catalog import SignalError
from specloco.env import signals as sig
from specloco.robot import constants as C
from specloco.robot import foot_site_ids, load_model

CONTRACT_STEP = (
    "vx vy wz vx_cmd vy_cmd wz_cmd vx_error vy_error wz_error vel_error_norm roll pitch tilt base_height "
    "com_height joint_torque max_abs_torque joint_vel power contact_fl contact_fr contact_hl contact_hr "
    "contact_count foot_slip swing_clearance action_rate"
).split()
CONTRACT_WINDOW = (
    "p_flight p_1contact p_2contact p_3plus p_diag2 p_front_pair p_hind_pair duty_factor diag_sync_error "
    "front_sync_error hind_sync_error front_hind_phase"
).split()

FL, FR, HL, HR = (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1)


def _or(*ps):
    return tuple(int(any(p[i] for p in ps)) for i in range(4))


def window_of(rows, w=20, vx=None) -> sig.SignalWindow:
    """The window after pushing ``rows`` (contacts) and the forward velocities ``vx`` (default 0), in order."""
    win = sig.SignalWindow.empty(w)
    for r, v in zip(rows, [0.0] * len(rows) if vx is None else vx, strict=True):
        win = win.push(jnp.asarray(r, jnp.float32), jnp.float32(v))
    return win


def rot_x(a):
    return np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])


def rot_y(a):
    return np.array([[np.cos(a), 0, np.sin(a)], [0, 1, 0], [-np.sin(a), 0, np.cos(a)]])


def rot_z(a):
    return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])


def make_inputs(**kw) -> sig.SignalInputs:
    foot_pos = np.array(kw.pop("foot_pos", [[0.2, 0.1, 0.0175], [0.2, -0.1, 0.0175], [-0.2, 0.1, 0.0175], [-0.2, -0.1, 0.0175]]))
    contact = sig.foot_contact(jnp.asarray(foot_pos, jnp.float32))
    window = kw.pop("window", window_of([np.asarray(contact)]))
    base = dict(
        base_pos=[0.0, 0.0, 0.25], base_rot=np.eye(3), lin_vel_body=[0.0, 0.0, 0.0], ang_vel_body=[0.0, 0.0, 0.0],
        com_pos=[0.0, 0.0, 0.24], joint_pos=C.HOME_JOINTS, joint_vel=np.zeros(12), joint_torque=np.zeros(12),
        foot_pos=foot_pos, foot_vel=np.zeros((4, 3)), contact=contact, foot_force=np.zeros(4), command=[0.0, 0.0, 0.0],
        action=np.zeros(12), last_action=np.zeros(12),
    )
    base.update(kw)
    return sig.SignalInputs(**{k: jnp.asarray(v, jnp.float32) for k, v in base.items()}, window=window)


@pytest.fixture(scope="module")
def compute():
    return jax.jit(sig.compute_signals)


def test_catalogue_contract():
    assert tuple(sig.SIGNAL_FNS) == tuple(catalog.SIGNALS)  # one compute function per catalogued name
    assert set(CONTRACT_STEP) <= set(catalog.signal_names("step"))
    assert set(CONTRACT_WINDOW) <= set(catalog.signal_names("window"))
    assert catalog.signal_names() == tuple(catalog.SIGNALS)
    assert catalog.signal_names("window")[: len(CONTRACT_WINDOW)] == tuple(CONTRACT_WINDOW)
    for s in catalog.SIGNALS.values():
        assert s.kind in ("step", "window") and s.unit and len(s.description) > 20
        assert isinstance(s.shape, tuple)
    assert catalog.SIGNALS["joint_torque"].shape == (12,) and catalog.SIGNALS["joint_vel"].shape == (12,)
    assert "joint_torque" not in catalog.scalar_signal_names()
    md = catalog.signals_markdown()
    for n in catalog.SIGNALS:
        assert f"`{n}`" in md
    with pytest.raises(SignalError, match="valid signals"):
        catalog.get_signal_info("speed")
    with pytest.raises(SignalError):
        catalog.signal_names("often")


def test_shapes_and_dtypes(compute):
    out = compute(make_inputs())
    assert set(out) == set(catalog.SIGNALS)  # jit returns dicts with sorted keys
    for n, v in out.items():
        assert v.shape == catalog.SIGNALS[n].shape and v.dtype == jnp.float32, n
    z = sig.zero_signals()
    assert jax.tree_util.tree_structure(z) == jax.tree_util.tree_structure(out)


def test_velocity_and_command_signals(compute):
    out = compute(make_inputs(lin_vel_body=[0.5, -0.2, 0.1], ang_vel_body=[0.01, 0.02, 0.3], command=[1.0, 0.1, -0.2]))
    assert float(out["vx"]) == pytest.approx(0.5)
    assert float(out["vy"]) == pytest.approx(-0.2)
    assert float(out["vz"]) == pytest.approx(0.1)
    assert float(out["wx"]) == pytest.approx(0.01) and float(out["wy"]) == pytest.approx(0.02)
    assert float(out["wz"]) == pytest.approx(0.3)
    assert [float(out[k]) for k in ("vx_cmd", "vy_cmd", "wz_cmd")] == pytest.approx([1.0, 0.1, -0.2])
    assert float(out["vx_error"]) == pytest.approx(0.5)  # |1.0 - 0.5|
    assert float(out["vy_error"]) == pytest.approx(0.3)  # |0.1 - (-0.2)|
    assert float(out["wz_error"]) == pytest.approx(0.5)  # |-0.2 - 0.3|
    assert float(out["vel_error_norm"]) == pytest.approx(np.sqrt(0.5**2 + 0.3**2))  # 0.5831


# (vx, vy, wz) and command (vx_cmd, vy_cmd, wz_cmd) -> (vx_rel_error, vy_rel_error, wz_rel_error), all floors 0.10
REL_CASES = [
    # zero command: every divisor is the floor 0.10
    ((0.03, -0.04, 0.02), (0.0, 0.0, 0.0), (0.3, 0.4, 0.2)),  # 0.03/0.1, 0.04/0.1, 0.02/0.1
    ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),  # standing still at a zero command: 0, not 0/0
    # |command| 0.05 < floor: still divided by 0.10
    ((0.0, 0.1, 0.05), (0.05, 0.05, -0.05), (0.5, 0.5, 1.0)),  # 0.05/0.1, 0.05/0.1, |-0.05-0.05|/0.1
    ((0.02, -0.1, -0.05), (-0.05, -0.05, 0.05), (0.7, 0.5, 1.0)),  # |-0.05-0.02|/0.1, 0.05/0.1, 0.1/0.1
    # |command| == floor: both readings agree
    ((0.0, 0.0, 0.0), (0.1, -0.1, 0.1), (1.0, 1.0, 1.0)),  # 0.1/0.1 on each axis
    # |command| above the floor: divided by the command
    ((0.4, -0.15, 0.1), (0.5, -0.2, 0.2), (0.2, 0.25, 0.5)),  # 0.1/0.5, 0.05/0.2, 0.1/0.2
    ((-0.7, 0.25, -0.5), (-1.0, 0.5, -1.0), (0.3, 0.5, 0.5)),  # 0.3/1.0, 0.25/0.5, 0.5/1.0
    ((1.8, 0.0, 0.0), (1.5, 0.0, 0.0), (0.2, 0.0, 0.0)),  # 0.3/1.5: the same 0.3 m/s error as above, a smaller share
]


def test_relative_error_floors_are_the_catalogued_constants():
    # the hand-computed REL_CASES assume these floors
    assert (catalog.VX_REL_FLOOR, catalog.VY_REL_FLOOR, catalog.WZ_REL_FLOOR) == (0.10, 0.10, 0.10)
    for name, floor, unit in (("vx_rel_error", catalog.VX_REL_FLOOR, "m/s"), ("vy_rel_error", catalog.VY_REL_FLOOR, "m/s"),
                              ("wz_rel_error", catalog.WZ_REL_FLOOR, "rad/s")):
        info = catalog.SIGNALS[name]
        assert info.unit == "1" and info.shape == () and info.kind == "step" and name in catalog.NONNEGATIVE
        assert "relative to the command" in info.description and "normalised" in info.description
        assert "command-relative" in info.description and f"{floor:g} {unit}" in info.description


@pytest.mark.parametrize(("vel", "cmd", "want"), REL_CASES)
def test_command_relative_tracking_errors(compute, vel, cmd, want):
    out = compute(make_inputs(lin_vel_body=[vel[0], vel[1], 0.0], ang_vel_body=[0.0, 0.0, vel[2]], command=list(cmd)))
    got = [float(out[k]) for k in ("vx_rel_error", "vy_rel_error", "wz_rel_error")]
    assert got == pytest.approx(want, abs=1e-6)
    # the absolute errors are the numerators
    absolute = [float(out[k]) for k in ("vx_error", "vy_error", "wz_error")]
    assert absolute == pytest.approx([abs(c - v) for c, v in zip(cmd, vel)], abs=1e-6)


def test_relative_error_written_as_an_expression_is_the_signal(compute):
    """The form an LLM writes, ``|vx - vx_cmd| / max(|vx_cmd|, 0.1)``, evaluated by the STL engine on the
    computed signals, is the signal ``vx_rel_error`` (same floor)."""
    from specloco import stl

    names = ("vx", "vx_cmd", "vx_error", "vx_rel_error")
    rows = [compute(make_inputs(lin_vel_body=[v[0], 0.0, 0.0], command=[c[0], 0.0, 0.0])) for v, c, _ in REL_CASES]
    trace = {n: jnp.stack([r[n] for r in rows]) for n in names}  # [T] with T = len(REL_CASES)
    expr = stl.compile_formula(stl.parse_formula("abs(vx - vx_cmd) / max(abs(vx_cmd), 0.1) <= 0"), signals=names,
                               horizon=0)
    sig_ = stl.compile_formula(stl.parse_formula("vx_rel_error <= 0"), signals=names, horizon=0)
    np.testing.assert_allclose(expr.robustness(trace, {}), sig_.robustness(trace, {}), atol=1e-6)
    np.testing.assert_allclose(-sig_.robustness(trace, {}), [w[0] for _, _, w in REL_CASES], atol=1e-6)


def test_orientation_and_height(compute):
    # roll 0.1, pitch -0.2 under a yaw of 1.0: R = Rz(1.0) Ry(-0.2) Rx(0.1)
    out = compute(make_inputs(base_rot=rot_z(1.0) @ rot_y(-0.2) @ rot_x(0.1), base_pos=[3.0, -1.0, 0.25], com_pos=[3.0, -1.0, 0.24]))
    assert float(out["roll"]) == pytest.approx(0.1, abs=1e-6)
    assert float(out["pitch"]) == pytest.approx(-0.2, abs=1e-6)
    assert float(out["tilt"]) == pytest.approx(0.2, abs=1e-6)  # max(|0.1|, |-0.2|)
    # the up axis R e_z has R_zz = cos(pitch) cos(roll), whatever the yaw
    assert float(out["orientation_error"]) == pytest.approx(np.arccos(np.cos(0.2) * np.cos(0.1)), abs=1e-6)
    level = compute(make_inputs(base_rot=rot_z(2.0)))
    assert float(level["orientation_error"]) == 0.0 and float(level["tilt"]) == 0.0
    small = compute(make_inputs(base_rot=rot_x(1e-3)))
    assert float(small["orientation_error"]) == pytest.approx(1e-3, rel=1e-3)  # no float32 arccos plateau
    assert float(out["base_height"]) == pytest.approx(0.25)
    assert float(out["com_height"]) == pytest.approx(0.24)
    # sign convention: positive roll lifts the left side (+y), positive pitch lowers the nose (+x)
    left_up = rot_x(0.1) @ np.array([0.0, 1.0, 0.0])
    nose = rot_y(0.1) @ np.array([1.0, 0.0, 0.0])
    assert left_up[2] > 0 and nose[2] < 0


def test_torque_power_action(compute):
    tau = np.zeros(12)
    tau[[0, 5, 11]] = [1.0, -2.0, 17.5]
    qd = np.zeros(12)
    qd[[0, 5, 11]] = [3.0, 1.0, 0.0]
    act = np.zeros(12)
    act[[0, 1]] = [0.5, -1.0]
    last = np.zeros(12)
    last[[0, 1]] = [0.2, -0.6]
    q = C.HOME_JOINTS.copy()
    q[2] += 0.3
    out = compute(make_inputs(joint_torque=tau, joint_vel=qd, action=act, last_action=last, joint_pos=q))
    np.testing.assert_allclose(out["joint_torque"], tau)
    np.testing.assert_allclose(out["joint_vel"], qd)
    assert float(out["max_abs_torque"]) == pytest.approx(17.5)
    assert float(out["power"]) == pytest.approx(5.0)  # |1*3| + |-2*1| + |17.5*0|
    assert float(out["action_rate"]) == pytest.approx(0.09 + 0.16)  # 0.3^2 + 0.4^2
    expected = np.zeros(12)
    expected[2] = 0.3
    np.testing.assert_allclose(out["joint_pos_offset"], expected, atol=1e-6)


def test_contacts_slip_clearance(compute):
    r = C.FOOT_RADIUS
    foot_pos = [[0.2, 0.1, r + 0.0005], [0.2, -0.1, r + 0.002], [-0.2, 0.1, r], [-0.2, -0.1, r + 0.05]]
    foot_vel = [[0.3, 0.4, 0.0], [2.0, 0.0, 0.0], [0.1, 0.0, -0.5], [0.0, 3.0, 0.0]]
    out = compute(make_inputs(foot_pos=foot_pos, foot_vel=foot_vel))
    # FL 0.5 mm and HL 0 mm above the floor are down; FR (2 mm) and HR (50 mm) are up
    assert [float(out[k]) for k in ("contact_fl", "contact_fr", "contact_hl", "contact_hr")] == [1, 0, 1, 0]
    assert float(out["contact_count"]) == 2
    assert float(out["foot_slip"]) == pytest.approx(0.5)  # max(|(0.3, 0.4)| = 0.5, |(0.1, 0)| = 0.1); FR/HR are up
    assert float(out["swing_clearance"]) == pytest.approx(0.05)  # the highest foot bottom
    np.testing.assert_allclose(out["foot_height"], [0.0005, 0.002, 0.0, 0.05], atol=1e-6)
    np.testing.assert_allclose(out["foot_speed"], [0.5, 2.0, 0.1, 3.0], atol=1e-6)
    up = compute(make_inputs(foot_pos=[[0, 0, 0.2]] * 4, foot_vel=foot_vel))
    assert float(up["foot_slip"]) == 0.0 and float(up["contact_count"]) == 0


def window_signals(compute, rows, w=20):
    return {k: float(v) for k, v in compute(make_inputs(window=window_of(rows, w))).items() if k in CONTRACT_WINDOW}


def test_window_diagonal_pair_10_steps(compute):
    out = window_signals(compute, [_or(FL, HR)] * 10)  # FL+HR for 10 steps (window not yet full)
    assert out["p_diag2"] == 1 and out["p_2contact"] == 1 and out["duty_factor"] == 0.5
    assert out["p_flight"] == 0 and out["p_1contact"] == 0 and out["p_3plus"] == 0
    assert out["p_front_pair"] == 0 and out["p_hind_pair"] == 0
    assert out["diag_sync_error"] == 0  # FL == HR and FR == HL at every step
    assert out["front_sync_error"] == 1 and out["hind_sync_error"] == 1  # FL != FR, HL != HR always


def test_window_trot(compute):
    rows = ([_or(FL, HR)] * 5 + [_or(FR, HL)] * 5) * 2
    out = window_signals(compute, rows)
    assert out["p_diag2"] == 1 and out["diag_sync_error"] == 0 and out["duty_factor"] == 0.5
    assert out["front_sync_error"] == 1 and out["hind_sync_error"] == 1
    assert out["front_hind_phase"] == 0  # front and hind pair means are 0.5 at every step: no offset


def test_window_bound_phase(compute):
    front, hind = _or(FL, FR), _or(HL, HR)
    out = window_signals(compute, ([front] * 5 + [hind] * 5) * 2)
    assert out["p_front_pair"] == 0.5 and out["p_hind_pair"] == 0.5 and out["p_2contact"] == 1
    assert out["front_sync_error"] == 0 and out["hind_sync_error"] == 0
    assert out["diag_sync_error"] == 1  # FL != HR and FR != HL at every step
    assert out["p_diag2"] == 0
    # the hind pattern repeats the front pattern 5 steps later: lag 5 of n = 20
    assert out["front_hind_phase"] == pytest.approx(0.25)


def test_window_bound_phase_partial_window(compute):
    front, hind = _or(FL, FR), _or(HL, HR)
    out = window_signals(compute, [front] * 3 + [hind] * 7)  # n = 10 valid rows
    # h = 1 - f, so every lag 3..7 (no overlap of the 3-step front block with itself) ties; the smallest wins: 3/10
    assert out["front_hind_phase"] == pytest.approx(0.3)
    assert out["p_front_pair"] == pytest.approx(0.3) and out["p_hind_pair"] == pytest.approx(0.7)


def test_window_pronk_walk_single(compute):
    allf = _or(FL, FR, HL, HR)
    out = window_signals(compute, [allf] * 10 + [(0, 0, 0, 0)] * 10)
    assert out["p_flight"] == 0.5 and out["p_3plus"] == 0.5 and out["duty_factor"] == 0.5
    assert out["front_hind_phase"] == 0  # front and hind move together
    assert out["front_sync_error"] == 0 and out["hind_sync_error"] == 0 and out["diag_sync_error"] == 0
    walk = [_or(FR, HL, HR), _or(FL, HL, HR), _or(FL, FR, HR), _or(FL, FR, HL)] * 5
    out = window_signals(compute, walk)
    assert out["p_3plus"] == 1 and out["duty_factor"] == 0.75 and out["p_2contact"] == 0
    assert out["front_sync_error"] == 0.5 and out["hind_sync_error"] == 0.5  # one of each pair lifted half the time
    assert out["diag_sync_error"] == 0.5  # every step exactly one diagonal pair is split
    out = window_signals(compute, [FL, FR, HL, HR])
    assert out["p_1contact"] == 1 and out["duty_factor"] == 0.25


def window_signals_of(compute, win):
    return {k: float(v) for k, v in compute(make_inputs(window=win)).items() if k in CONTRACT_WINDOW}


def test_window_drops_old_rows(compute):
    win = window_of([(0, 0, 0, 0)] * 5 + [(1, 1, 1, 1)] * 20)  # 25 pushes into W = 20
    assert int(win.count) == 20
    out = window_signals_of(compute, win)
    assert out["p_flight"] == 0 and out["p_3plus"] == 1
    small = window_of([(1, 1, 1, 1)] * 3 + [(0, 0, 0, 0)], w=4)
    out = window_signals_of(compute, small)
    assert out["p_flight"] == 0.25  # W = 4 window: 1 flight row of 4


def test_stride_averaged_forward_speed_and_its_relative_error(compute):
    # a surging gait: vx alternates 0.3, 0.7 m/s; 25 pushes into W = 20 keep the last 20 (ten of each):
    # mean 0.5; at command 0.5 the stride-averaged error is 0 where the per-step one is |0.5 - 0.7| / 0.5
    surge = [0.3, 0.7] * 12 + [0.3]  # 25 pushes, newest 0.3; the window holds pushes 6..25
    win = window_of([(1, 0, 0, 1)] * 25, vx=surge)
    out = compute(make_inputs(window=win, lin_vel_body=[0.3, 0.0, 0.0], command=[0.5, 0.0, 0.0]))
    assert float(out["vx_window_mean"]) == pytest.approx(0.5, abs=1e-6)
    assert float(out["vx_window_rel_error"]) == pytest.approx(0.0, abs=1e-6)
    assert float(out["vx_rel_error"]) == pytest.approx(0.4, abs=1e-6)  # |0.5 - 0.3| / 0.5
    # smooth but slow: 0.4 m/s held, command 0.5: (0.5 - 0.4) / 0.5 = 0.2
    out = compute(make_inputs(window=window_of([(1, 0, 0, 1)] * 20, vx=[0.4] * 20), command=[0.5, 0.0, 0.0]))
    assert float(out["vx_window_rel_error"]) == pytest.approx(0.2, abs=1e-6)
    # a partial window at episode start (3 steps: 0.1, 0.2, 0.6 -> mean 0.3) and the 0.10 m/s floor
    # at a zero command: |0 - 0.3| / 0.10 = 3
    out = compute(make_inputs(window=window_of([(1, 1, 1, 1)] * 3, vx=[0.1, 0.2, 0.6]), command=[0.0, 0.0, 0.0]))
    assert float(out["vx_window_mean"]) == pytest.approx(0.3, abs=1e-6)
    assert float(out["vx_window_rel_error"]) == pytest.approx(3.0, abs=1e-5)
    # negative speeds average as they are (walking backwards)
    out = compute(make_inputs(window=window_of([(1, 1, 1, 1)] * 2, vx=[-0.2, -0.4]), command=[0.5, 0.0, 0.0]))
    assert float(out["vx_window_mean"]) == pytest.approx(-0.3, abs=1e-6)
    assert float(out["vx_window_rel_error"]) == pytest.approx(1.6, abs=1e-6)  # (0.5 + 0.3) / 0.5
    assert "vx_window_mean" not in catalog.NONNEGATIVE and "vx_window_rel_error" in catalog.NONNEGATIVE


def test_inputs_from_mjx_data():
    m = load_model()
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    d.qvel[0:3] = [0.0, 0.5, 0.0]  # world +y; the yaw of +90 deg below makes it body +x
    q = np.zeros(4)
    mujoco.mju_axisAngle2Quat(q, np.array([0.0, 0.0, 1.0]), np.pi / 2)
    d.qpos[3:7] = q
    d.qvel[3:6] = [0.0, 0.0, 0.7]  # body-frame yaw rate
    mujoco.mj_forward(m, d)
    dx = mjx.put_data(m, d)
    bodies = np.asarray(m.site_bodyid[foot_site_ids(m)])
    inputs, win = sig.inputs_from_data(
        dx, torso_body=1, foot_sites=foot_site_ids(m), foot_bodies=bodies, command=jnp.array([1.0, 0.0, 0.0]),
        action=jnp.zeros(12), last_action=jnp.zeros(12), window=sig.SignalWindow.empty(20))
    out = sig.compute_signals(inputs)
    # yawed +90 deg: world +y is body +x
    assert float(out["vx"]) == pytest.approx(0.5, abs=1e-5) and float(out["vy"]) == pytest.approx(0.0, abs=1e-5)
    assert float(out["wz"]) == pytest.approx(0.7)
    assert float(out["base_height"]) == pytest.approx(0.28)
    assert float(out["contact_count"]) == 4  # feet start 0.25 mm above the floor (< 1 mm)
    assert int(win.count) == 1
    assert float(win.vx[-1]) == pytest.approx(0.5, abs=1e-5)  # the body-frame vx, pushed with the contacts
    assert float(out["vx_window_mean"]) == pytest.approx(0.5, abs=1e-5)
    assert float(out["vx_window_rel_error"]) == pytest.approx(0.5, abs=1e-5)  # |1.0 - 0.5| / 1.0
    # foot velocity from cvel equals the C API's site velocity
    for i, site in enumerate(foot_site_ids(m)):
        v = np.zeros(6)
        mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_SITE, int(site), v, 0)
        np.testing.assert_allclose(np.asarray(inputs.foot_vel[i]), v[3:], atol=1e-5)


def test_foot_force_against_mujoco_c():
    """Per-foot normal force from MJX data equals the C API's mj_contactForce of that foot's contact."""
    from specloco.robot import foot_geom_ids

    m = load_model()
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    for _ in range(150):  # settle onto the feet
        mujoco.mj_step(m, d)
    mujoco.mj_forward(m, d)
    want = np.zeros(4)
    f6 = np.zeros(6)
    feet = list(foot_geom_ids(m))
    for i in range(d.ncon):
        c = d.contact[i]
        mujoco.mj_contactForce(m, d, i, f6)
        foot = next(feet.index(g) for g in (c.geom1, c.geom2) if g in feet)
        want[foot] += f6[0]
    dx = mjx.put_data(m, d)
    bodies = np.asarray(m.site_bodyid[foot_site_ids(m)])
    inputs, _ = sig.inputs_from_data(
        dx, torso_body=1, foot_sites=foot_site_ids(m), foot_bodies=bodies, command=jnp.zeros(3),
        action=jnp.zeros(12), last_action=jnp.zeros(12), window=sig.SignalWindow.empty(20))
    out = sig.compute_signals(inputs)
    got = np.array([float(out[f"foot_force_{f}"]) for f in ("fl", "fr", "hl", "hr")])
    np.testing.assert_allclose(got, want, rtol=1e-4, atol=1e-3)
    assert want.sum() > 0.5 * mujoco.mj_getTotalmass(m) * 9.81  # the feet carry the robot
    assert got[2:].min() > 1.5 * got[:2].max()  # the hind feet carry more than the front ones here


def test_foot_force_after_mjx_steps_carries_the_weight(env_model, physics_steps):
    """Through MJX's own solver: standing still, the four normal forces sum to the robot's weight."""
    m = env_model
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, 0)
    dx = mjx.put_data(m, d)
    home = m.key_ctrl[0] if m.nkey and m.key_ctrl.size else d.ctrl
    ctrl = jnp.tile(jnp.asarray(home, jnp.float32), (physics_steps.count, 1))
    for _ in range(2):  # 250 steps (1 s) to settle
        dx, _ = physics_steps.run(dx, ctrl)
    force = np.asarray(sig.foot_normal_force(dx, dx.site_xpos[foot_site_ids(m)]))
    weight = mujoco.mj_getTotalmass(m) * 9.81
    assert force.sum() == pytest.approx(weight, rel=0.05)
    assert np.all(force > 0.1 * weight / 4)  # every foot bears load
