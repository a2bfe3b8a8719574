"""Render MuJoCo ``qpos`` frames to an MP4 offscreen (EGL or OSMesa), never raising on missing GL.

Rendering runs in a child process per GL backend (see ``_render_worker.py``): the backend is fixed
when mujoco first loads GL, and a broken driver must not take the caller down. Backends are tried in
order — the user's ``MUJOCO_GL`` if set, then ``egl``, then ``osmesa`` — and the first that works
writes the video (H.264 through imageio-ffmpeg's bundled ffmpeg). When none works the result says
``no GL available: <reason per backend>`` so a report can print it and carry on.

On Debian/Ubuntu, EGL comes with ``libegl1`` + ``libegl-mesa0`` (software rendering via llvmpipe
when there is no GPU) and OSMesa with ``libosmesa6``; PyOpenGL is a Python dependency.
"""

from __future__ import annotations

import dataclasses
import functools
import os
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

import mujoco
import numpy as np

from specloco.eval.errors import EvalError

DEFAULT_BACKENDS: tuple[str, ...] = ("egl", "osmesa")
_WORKER = Path(__file__).with_name("_render_worker.py")


@dataclasses.dataclass(frozen=True)
class VideoResult:
    """Outcome of :func:`render_video`.

    Attributes:
      path: the MP4 written, or None.
      backend: the GL backend that rendered it ("egl", "osmesa", ...), or None.
      message: None on success; otherwise "no GL available: ..." or the rendering error.
      frames: number of frames written.
    """

    path: Path | None
    backend: str | None
    message: str | None
    frames: int = 0

    @property
    def ok(self) -> bool:
        return self.path is not None


def candidate_backends(backends: Sequence[str] | None = None) -> tuple[str, ...]:
    """Backends to try: ``backends`` if given, else the user's MUJOCO_GL (if set) then egl, osmesa."""
    if backends:
        return tuple(dict.fromkeys(backends))
    user = os.environ.get("MUJOCO_GL", "").strip().lower()
    return tuple(dict.fromkeys(([user] if user else []) + list(DEFAULT_BACKENDS)))


def _env_for(backend: str) -> dict[str, str]:
    env = dict(os.environ)
    env["MUJOCO_GL"] = backend
    if backend in ("egl", "osmesa"):
        env["PYOPENGL_PLATFORM"] = backend
    else:
        env.pop("PYOPENGL_PLATFORM", None)
    return env


def _tail(text: str, n: int = 300) -> str:
    lines = [ln for ln in text.strip().splitlines() if ln.strip()]
    s = lines[-1] if lines else "failed without a message"
    return s if len(s) <= n else s[: n - 3] + "..."


def _run_worker(backend: str, args: list[str], timeout: float) -> tuple[bool, str]:
    try:
        proc = subprocess.run([sys.executable, str(_WORKER), *args], env=_env_for(backend), capture_output=True,
                              text=True, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        return False, f"timed out after {timeout:g} s"
    except OSError as err:
        return False, f"cannot start the render worker: {err.strerror}"
    if proc.returncode == 0:
        return True, ""
    return False, _tail(proc.stderr or proc.stdout) + (f" (exit {proc.returncode})" if proc.returncode > 0
                                                        else f" (signal {-proc.returncode})")


@functools.lru_cache(maxsize=8)
def _probe_cached(backends: tuple[str, ...], timeout: float) -> tuple[str | None, str]:
    reasons = []
    for b in backends:
        ok, why = _run_worker(b, ["--probe"], timeout)
        if ok:
            return b, ""
        reasons.append(f"{b}: {why}")
    return None, "no GL available: " + "; ".join(reasons)


def gl_backend(backends: Sequence[str] | None = None, timeout: float = 60.0) -> tuple[str | None, str]:
    """Find a working offscreen GL backend by rendering a tiny scene in a child process (cached).

    Returns:
      (backend, "") when one works, else (None, "no GL available: <backend>: <reason>; ...").
    """
    return _probe_cached(candidate_backends(backends), float(timeout))


def _round16(v: int) -> int:
    return max(16, int(round(v / 16.0)) * 16)


def render_video(model, qpos, out_path: str | os.PathLike, *, fps: float = 50.0, width: int = 640,
                 height: int = 480, every: int = 1, camera: str | int | None = None, track_body: int = 1,
                 distance: float = 0.0, azimuth: float = 135.0, elevation: float = -20.0,
                 backends: Sequence[str] | None = None, timeout: float = 600.0) -> VideoResult:
    """Render a sequence of ``qpos`` frames to an MP4 file.

    Args:
      model: a ``mujoco.MjModel``, or a path to an MJCF (.xml) or compiled (.mjb) model.
      qpos: [N, nq] joint positions, one frame each.
      out_path: MP4 to write (atomically; parent folders are created).
      fps: frame rate of the video (50 = real time at a 0.02 s control step with every = 1).
      width, height: frame size in pixels, rounded to multiples of 16 (H.264 macro blocks).
      every: keep every ``every``-th frame.
      camera: a named or numbered model camera; default a tracking camera on body ``track_body``.
      track_body, distance, azimuth, elevation: the tracking camera (distance 0 = 2 × model extent).
      backends: GL backends to try, in order (default: MUJOCO_GL if set, then egl, osmesa).
      timeout: seconds allowed per backend attempt.

    Returns:
      A :class:`VideoResult`; GL problems are reported in it, never raised ("no GL available: ..."
      when no backend can render at all, "video rendering failed: ..." when GL works but the video
      could not be made).

    Raises:
      EvalError: for bad input (unreadable model, qpos of the wrong shape).
    """
    if isinstance(model, (str, os.PathLike)):
        mpath = Path(model)
        try:
            model = (mujoco.MjModel.from_binary_path(str(mpath)) if mpath.suffix == ".mjb"
                     else mujoco.MjModel.from_xml_path(str(mpath)))
        except (ValueError, OSError) as err:
            raise EvalError(f"cannot load model {mpath}: {err}") from err
    q = np.asarray(qpos, dtype=np.float64)
    if q.ndim != 2 or q.shape[1] != model.nq or q.shape[0] == 0:
        raise EvalError(f"qpos must have shape [N > 0, nq = {model.nq}], got {q.shape}")
    if every < 1:
        raise EvalError(f"every must be >= 1, got {every}")
    q = q[::every]
    out = Path(out_path)
    out.parent.mkdir(parents=True, exist_ok=True)
    reasons = []
    with tempfile.TemporaryDirectory(prefix="specloco-video-") as tmp:
        mjb = Path(tmp) / "model.mjb"
        mujoco.mj_saveModel(model, str(mjb), None)
        frames = Path(tmp) / "frames.npz"
        np.savez(frames, qpos=q)
        part = out.with_name(f".{out.name}.part.mp4")
        args = [str(mjb), str(frames), str(part), "--width", str(_round16(width)), "--height",
                str(_round16(height)), "--fps", f"{fps:g}", "--track-body", str(track_body),
                "--distance", f"{distance:g}", "--azimuth", f"{azimuth:g}", "--elevation", f"{elevation:g}"]
        if camera is not None:
            args += ["--camera", str(camera)]
        for b in candidate_backends(backends):
            ok, why = _run_worker(b, args, timeout)
            if ok and part.exists() and part.stat().st_size > 0:
                os.replace(part, out)
                return VideoResult(out, b, None, int(q.shape[0]))
            reasons.append(f"{b}: {why or 'wrote no video'}")
            part.unlink(missing_ok=True)
    found, _ = gl_backend(backends)
    if found is not None:  # GL itself works: the failure is in rendering or encoding, say so
        return VideoResult(None, None, "video rendering failed: " + "; ".join(reasons))
    return VideoResult(None, None, "no GL available: " + "; ".join(reasons))
