"""``make wheelhouse``: the locked wheels a GPU environment with its own CUDA jax lacks, for an offline install.

The target is an air-gapped GPU node (docs/gpu.md, "An air-gapped GPU node") whose Python environment
already has a CUDA build of jax with numpy, scipy, absl-py, etils, msgpack, tensorstore, pyyaml, rich
and the rest of a scientific stack (a cluster module, a JAX container image), but no brax and no
MuJoCo. The wheelhouse holds, at the versions of ``requirements/lock-cuda12.txt``:

* what such an environment lacks and a training + evaluation run imports: brax, mujoco (+ mujoco-core,
  the compiled bindings), mujoco-mjx, trimesh, jaxopt, ml-collections, tensorboardx, lark, json-repair,
  glfw, pyopengl;
* flax, optax and orbax-checkpoint, which such environments often have at versions of their own:
  brax 0.14.2 was tested with the locked ones, and all three are pure Python (one wheel serves every
  Python).

Left out on purpose: jax, jaxlib and the CUDA plugins (the node's), numpy / scipy (built with the
node's jax), mujoco-studio (an optional viewer; ``import mujoco`` works without it), the LLM client
(openai and its pydantic / httpx chain: the campaign calls no LLM), imageio-ffmpeg (30 MB per
platform, for videos only) and the test / benchmark extras. ``pip install --no-deps`` installs the
set, so a dependency left out is never fetched (there is no network) and never missing at import.

Binary wheels are downloaded for each Python in :data:`PYTHONS`; specloco needs Python >= 3.11
(pyproject's ``requires-python``), so 3.10 is not included. The folder holds ``requirements.txt``
(the pins, one per package) for ``pip install --no-index --find-links wheelhouse``.
"""

from __future__ import annotations

import argparse
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from specloco.errors import SpeclocoError

LOCK = Path("requirements/lock-cuda12.txt")
WHEELHOUSE = Path("wheelhouse")
BUDGET_MIB = 64.0
"""Default size limit of the folder, MiB: the set is ~33 MiB for two Pythons, so a folder far above it
means a large package (a CUDA library, jaxlib) was added by mistake. ``--budget-mib`` changes it."""
MiB = 1 << 20

#: Packages included (their locked versions), in install order. See the module docstring for why.
PACKAGES: tuple[str, ...] = (
    "mujoco-core", "mujoco", "glfw", "pyopengl", "trimesh", "mujoco-mjx",
    "flax", "optax", "orbax-checkpoint", "jaxopt", "ml-collections", "tensorboardx", "brax",
    "lark", "json-repair",
)
#: Python versions (major.minor) whose binary wheels are included (CUDA jax images commonly ship 3.12).
PYTHONS: tuple[str, ...] = ("3.12", "3.11")
#: Platform tags pip may match (it matches a manylinux tag exactly, so several are named).
PLATFORMS: tuple[str, ...] = ("manylinux_2_28_x86_64", "manylinux_2_27_x86_64", "manylinux_2_17_x86_64",
                              "manylinux2014_x86_64", "manylinux1_x86_64")


class WheelhouseError(SpeclocoError):
    """The wheelhouse cannot be built (a package missing from the lock, a failed download, too large)."""


@dataclass(frozen=True)
class WheelhouseConfig:
    """How ``make wheelhouse`` builds the folder.

    Attributes:
      lock: the lock file whose versions are used.
      out: the wheelhouse folder (replaced as a whole when the build succeeds).
      pythons: Python versions (``3.12``) whose binary wheels are downloaded.
      budget_mib: the largest total size allowed (:data:`BUDGET_MIB`).
      python: the interpreter that runs ``pip download``.
    """

    lock: Path = LOCK
    out: Path = WHEELHOUSE
    pythons: tuple[str, ...] = PYTHONS
    budget_mib: float = BUDGET_MIB
    python: str = sys.executable

    def __post_init__(self) -> None:
        for v in self.pythons:
            if not re.fullmatch(r"3\.\d+", v):
                raise WheelhouseError(f"python version {v!r}: expected MAJOR.MINOR such as 3.12")
        if not self.budget_mib > 0:
            raise WheelhouseError(f"budget_mib={self.budget_mib!r}: must be > 0")


def locked_versions(lock: Path) -> dict[str, str]:
    """``name -> version`` of a uv-compiled lock (names normalised; markered duplicates keep the last)."""
    try:
        text = Path(lock).read_text(encoding="utf-8")
    except OSError as err:
        raise WheelhouseError(f"cannot read the lock {lock}: {err}") from None
    out: dict[str, str] = {}
    for line in text.splitlines():
        m = re.match(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==([^\s;]+)", line)
        if m:
            out[normalize(m.group(1))] = m.group(2)
    return out


def normalize(name: str) -> str:
    """PEP 503 name normalisation (``Orbax_Checkpoint`` -> ``orbax-checkpoint``)."""
    return re.sub(r"[-_.]+", "-", name).lower()


def pins(lock: Path, packages: tuple[str, ...] = PACKAGES) -> list[str]:
    """``name==version`` for every included package, from ``lock``."""
    versions = locked_versions(lock)
    missing = [n for n in packages if normalize(n) not in versions]
    if missing:
        raise WheelhouseError(f"{lock} does not lock {missing}; run `make lock` or change PACKAGES")
    return [f"{n}=={versions[normalize(n)]}" for n in packages]


def _download(cfg: WheelhouseConfig, pin: str, python: str, dest: Path) -> None:
    cmd = [cfg.python, "-m", "pip", "download", "--quiet", "--no-deps", "--only-binary=:all:",
           "--implementation", "cp", "--python-version", python, "--dest", str(dest)]
    for p in PLATFORMS:
        cmd += ["--platform", p]
    cmd.append(pin)
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise WheelhouseError(f"pip download {pin} for Python {python} failed:\n{proc.stderr.strip()[-2000:]}")


def folder_mib(path: Path) -> float:
    """Total size of the files under ``path`` in MiB."""
    return sum(p.stat().st_size for p in Path(path).rglob("*") if p.is_file()) / MiB


def build(cfg: WheelhouseConfig) -> tuple[Path, float, list[str]]:
    """Download the wheels into a temp folder beside ``cfg.out``, check the size limit, then swap it in.

    Returns:
      (the folder, its size in MiB, the wheel file names).

    Raises:
      WheelhouseError: a pin missing from the lock, a download failing, or the total over budget (the
        previous wheelhouse, if any, is then left as it was).
    """
    wanted = pins(cfg.lock)
    out = Path(cfg.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.", dir=out.parent))
    try:
        for pin in wanted:
            for python in cfg.pythons:  # pure-Python wheels are downloaded once (pip sees the file is there)
                _download(cfg, pin, python, tmp)
        (tmp / "requirements.txt").write_text(
            "# written by `make wheelhouse` from " + str(cfg.lock) + "; install with\n"
            "# pip install --no-index --find-links wheelhouse --no-deps -r wheelhouse/requirements.txt\n"
            + "\n".join(wanted) + "\n", encoding="utf-8")
        size = folder_mib(tmp)
        if size > cfg.budget_mib:
            listing = "\n".join(f"  {p.stat().st_size / MiB:6.1f} MiB  {p.name}"
                                for p in sorted(tmp.glob("*.whl"), key=lambda p: -p.stat().st_size))
            raise WheelhouseError(f"the wheelhouse would be {size:.1f} MiB, over the {cfg.budget_mib:g} MiB budget "
                                  f"(Pythons {', '.join(cfg.pythons)}); include fewer Pythons, e.g. "
                                  f"`make wheelhouse WHEEL_PYTHONS=3.12`:\n{listing}")
        if out.exists():
            shutil.rmtree(out)
        tmp.rename(out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return out, size, sorted(p.name for p in out.glob("*.whl"))


def main(argv: list[str] | None = None) -> int:
    """``python -m specloco.campaign.wheelhouse [--python 3.12 ...] [--out wheelhouse] [--lock ...]``."""
    ap = argparse.ArgumentParser(prog="python -m specloco.campaign.wheelhouse", description=__doc__.splitlines()[0])
    ap.add_argument("--python", action="append", default=None, metavar="3.12",
                    help=f"Python version whose binary wheels to include (repeatable; default {' '.join(PYTHONS)})")
    ap.add_argument("--out", type=Path, default=WHEELHOUSE)
    ap.add_argument("--lock", type=Path, default=LOCK)
    ap.add_argument("--budget-mib", type=float, default=BUDGET_MIB,
                    help=f"fail if the folder would be larger (default {BUDGET_MIB:g} MiB)")
    args = ap.parse_args(argv)
    pythons = tuple(v for item in (args.python or PYTHONS) for v in item.replace(",", " ").split())
    try:
        cfg = WheelhouseConfig(lock=args.lock, out=args.out, pythons=pythons, budget_mib=args.budget_mib)
        out, size, wheels = build(cfg)
    except WheelhouseError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    for w in wheels:
        print(f"  {(out / w).stat().st_size / MiB:6.1f} MiB  {w}")
    print(f"wheelhouse {out}: {len(wheels)} wheels, {size:.1f} MiB of {cfg.budget_mib:g} MiB "
          f"(Pythons {', '.join(cfg.pythons)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
