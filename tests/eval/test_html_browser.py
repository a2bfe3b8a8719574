"""report.html in a real headless Chromium: loads without a console message, every image and video
resolves, and a screenshot is not blank. Skips when no Chromium is installed (`make browser`)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from test_html import make_run

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
         "--allow-file-access-from-files")


def _browser() -> str | None:
    env = os.environ.get("CHROMIUM")
    return env if env and shutil.which(env) else next((b for b in map(shutil.which, BROWSERS) if b), None)


pytestmark = [pytest.mark.slow,
              pytest.mark.skipif(_browser() is None, reason="no chromium binary on PATH (install it with `make browser`)")]


def _run(args, tmp_path) -> subprocess.CompletedProcess:
    # A profile per call: a shared one would carry state (and a lock) between calls.
    profile = tmp_path / f"profile{len(list(tmp_path.glob('profile*')))}"
    return subprocess.run([_browser(), *FLAGS, f"--user-data-dir={profile}", *args], capture_output=True, text=True,
                          timeout=120, check=False)


def test_report_loads_resolves_its_media_and_renders(tmp_path):
    from specloco.eval import video

    has_gl = video.gl_backend()[0] is not None
    page = make_run(tmp_path / "run", video=has_gl).with_name("report.html")
    url = page.resolve().as_uri()

    # The page sets <html data-media> once every image and video has loaded or failed.
    r = _run(["--enable-logging=stderr", "--v=0", "--virtual-time-budget=20000", "--dump-dom", url], tmp_path)
    assert r.returncode == 0, r.stderr[-2000:]
    console = [line for line in r.stderr.splitlines() if ":CONSOLE" in line]
    assert not console, "console messages:\n" + "\n".join(console)
    status = re.search(r'<html[^>]*data-media="([^"]*)"', r.stdout)
    assert status, r.stdout[:500]
    n_videos = 2 if has_gl else 0
    n_images = page.read_text(encoding="utf-8").count("<img ")
    assert n_images >= 10 and status.group(1) == f"ok images={n_images} videos={n_videos}", status.group(1)

    shot = tmp_path / "shot.png"
    r = _run(["--window-size=1280,1600", f"--screenshot={shot}", url], tmp_path)
    assert r.returncode == 0 and shot.is_file(), r.stderr[-2000:]
    from PIL import Image

    pixels = np.asarray(Image.open(shot).convert("L"), dtype=np.float64)
    assert pixels.shape == (1600, 1280)
    assert pixels.std() > 10, f"screenshot looks blank (pixel std {pixels.std():.1f})"
    assert (pixels < 128).mean() > 0.01  # text and plots, not only the white page


def test_a_broken_image_is_reported_by_the_page(tmp_path):
    page = make_run(tmp_path / "run").with_name("report.html")
    Path(page.parent / "plots" / "cot_vs_speed_mg.png").unlink()
    r = _run(["--virtual-time-budget=20000", "--dump-dom", page.resolve().as_uri()], tmp_path)
    status = re.search(r'<html[^>]*data-media="([^"]*)"', r.stdout)
    assert status and status.group(1).startswith("failed") and "plots/cot_vs_speed_mg.png" in status.group(1)
