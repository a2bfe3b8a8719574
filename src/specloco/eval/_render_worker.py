"""Offscreen render worker, run as a script in a child process by :mod:`specloco.eval.video`.

The GL backend (MUJOCO_GL / PYOPENGL_PLATFORM) is fixed when mujoco and PyOpenGL are first imported,
and a broken GL driver can crash the process that uses it, so each backend is tried in a fresh child.
This file imports only mujoco, numpy and imageio (not the specloco package) to start quickly.

Usage: _render_worker.py --probe
       _render_worker.py MODEL.mjb FRAMES.npz OUT.mp4 --width W --height H --fps F [--camera NAME]
                         [--track-body ID] [--distance D] [--azimuth A] [--elevation E]
"""

from __future__ import annotations

import argparse
import sys

import mujoco
import numpy as np

_PROBE_XML = """<mujoco><worldbody><light pos="0 0 3"/><geom type="plane" size="1 1 .1"/>
<body pos="0 0 .2"><freejoint/><geom type="box" size=".05 .05 .05" rgba="1 0 0 1"/></body></worldbody></mujoco>"""


def _camera(model, args):
    if args.camera is not None:
        return int(args.camera) if args.camera.lstrip("-").isdigit() else args.camera
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
    cam.trackbodyid = args.track_body
    cam.distance = args.distance if args.distance > 0 else 2.0 * float(model.stat.extent)
    cam.azimuth = args.azimuth
    cam.elevation = args.elevation
    return cam


def main(argv: list[str]) -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--probe", action="store_true")
    p.add_argument("model", nargs="?")
    p.add_argument("frames", nargs="?")
    p.add_argument("out", nargs="?")
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=480)
    p.add_argument("--fps", type=float, default=50.0)
    p.add_argument("--camera", default=None)
    p.add_argument("--track-body", type=int, default=1)
    p.add_argument("--distance", type=float, default=0.0)
    p.add_argument("--azimuth", type=float, default=135.0)
    p.add_argument("--elevation", type=float, default=-20.0)
    args = p.parse_args(argv)
    if args.probe:
        model = mujoco.MjModel.from_xml_string(_PROBE_XML)
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        with mujoco.Renderer(model, 32, 32) as r:
            r.update_scene(data)
            img = r.render()
        if img.shape != (32, 32, 3) or not img.any():
            print(f"probe rendered an empty image of shape {img.shape}", file=sys.stderr)
            return 3
        return 0

    import imageio  # ffmpeg's writer, needed for a video only (the probe runs without it)

    model = mujoco.MjModel.from_binary_path(args.model)
    model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), args.width)
    model.vis.global_.offheight = max(int(model.vis.global_.offheight), args.height)
    qpos = np.load(args.frames)["qpos"]
    data = mujoco.MjData(model)
    cam = _camera(model, args)
    writer = imageio.get_writer(args.out, format="FFMPEG", mode="I", fps=args.fps, codec="libx264",
                                pixelformat="yuv420p", macro_block_size=16, ffmpeg_log_level="error")
    try:
        with mujoco.Renderer(model, args.height, args.width) as r:
            for q in qpos:
                data.qpos[:] = q
                mujoco.mj_forward(model, data)
                r.update_scene(data, camera=cam)
                writer.append_data(r.render())
    finally:
        writer.close()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
