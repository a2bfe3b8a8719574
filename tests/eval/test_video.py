"""MP4 rendering with a tiny model of our own; skipped cleanly where no GL backend works."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from specloco.eval.errors import EvalError
from specloco.eval.video import candidate_backends, gl_backend, render_video

XML = """<mujoco><worldbody><light pos="0 0 3"/><geom type="plane" size="3 3 .1" rgba=".8 .8 .8 1"/>
<body name="torso" pos="0 0 .3"><freejoint/><geom type="box" size=".2 .1 .05" rgba="1 0 0 1"/></body>
</worldbody></mujoco>"""


@pytest.fixture(scope="module")
def model():
    return mujoco.MjModel.from_xml_string(XML)


def frames(model, n=12):
    q = np.tile(model.qpos0, (n, 1))
    q[:, 0] = np.linspace(0.0, 0.5, n)  # slide the box along x
    return q


def test_render_mp4(model, tmp_path):
    backend, why = gl_backend()
    if backend is None:
        pytest.skip(why)
    res = render_video(model, frames(model), tmp_path / "sub" / "box.mp4", width=64, height=64)
    assert res.ok, res.message
    assert res.backend == backend and res.frames == 12
    data = res.path.read_bytes()
    assert len(data) > 500 and data[4:8] == b"ftyp"  # an MP4 container
    assert not list((tmp_path / "sub").glob(".*part*"))


def test_model_from_xml_path_and_every(model, tmp_path):
    if gl_backend()[0] is None:
        pytest.skip("no GL")
    p = tmp_path / "box.xml"
    p.write_text(XML)
    res = render_video(p, frames(model, 10), tmp_path / "b.mp4", width=32, height=32, every=2)
    assert res.ok and res.frames == 5


def test_unusable_backend_is_reported_not_raised(model, tmp_path):
    res = render_video(model, frames(model, 3), tmp_path / "x.mp4", backends=["no-such-gl"])
    assert not res.ok and res.path is None
    assert res.message.startswith("no GL available: no-such-gl: ")
    assert not (tmp_path / "x.mp4").exists()


def test_bad_inputs_raise_typed_errors(model, tmp_path):
    with pytest.raises(EvalError, match=r"qpos must have shape \[N > 0, nq = 7\]"):
        render_video(model, np.zeros((4, 3)), tmp_path / "x.mp4")
    with pytest.raises(EvalError, match="cannot load model"):
        render_video(tmp_path / "missing.xml", np.zeros((4, 7)), tmp_path / "x.mp4")


def test_candidate_backends_respect_user_choice(monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "osmesa")
    assert candidate_backends() == ("osmesa", "egl")
    monkeypatch.delenv("MUJOCO_GL")
    assert candidate_backends() == ("egl", "osmesa")
    assert candidate_backends(["glfw"]) == ("glfw",)
