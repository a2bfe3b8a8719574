"""Expert datasets on disk: a self-describing folder of per-regime ``.npz`` files and ``meta.json``.

Layout (format ``specloco-expert-data``, version 1)::

    DATA_DIR/
      meta.json            # what the arrays are, where they came from, and a sha256 per file
      walking_trot.npz     # one file per gait regime present (any subset of the three)
      trot.npz
      bound.npz

Each ``<regime>.npz`` (``numpy.savez_compressed``, no pickled objects) holds, for ``N`` trajectories
of ``T`` control steps (0.02 s each):

==================  =================  ===========================================================
key                 shape / dtype      meaning
==================  =================  ===========================================================
``signals/<name>``  [N, T, *shape] f4  every signal listed in ``meta.json["signals"]`` (the env's
                                       signal registry), value at each control step
``command``         [N, T, 3] f4       commanded (vx, vy, wz) at each step ([N, 3] is accepted
                                       when reading and broadcast over time)
``regime``          [N] str            the gait regime of each trajectory; equals the file's regime
``contacts``        [N, T, 4] f4       foot contacts 0/1 in FEET order (FL, FR, HL, HR)
``done``            [N, T] bool        True at the step where the episode terminated
``seed``            [N] int64          per-trajectory seed
==================  =================  ===========================================================

A trajectory is *alive* up to and including its first ``done`` step; steps after it are padding
(collection freezes the state there) and never count in fitting or filtering. Every array must be
finite everywhere.

``meta.json``::

    {
      "format": "specloco-expert-data", "format_version": 1,
      "specloco_version": "0.1.0", "created": "2026-12-12T17:00:00+00:00",
      "control_dt": 0.02, "steps": 500,
      "expert": {"id": "scripted", ...}, "setting": "mg", "model": {"sha256": "..."},
      "signals": {"vx": {"unit": "m/s", "shape": [], "kind": "step", "description": "..."}, ...},
      "regimes": {
        "trot": {"file": "trot.npz", "sha256": "...", "content_sha256": "...", "trajectories": 50, "steps": 500,
                 "band": [0.7, 1.6], "seed": 0, "terminated": 0,
                 "commands": [[1.02, 0.0, 0.0], ...]},
        ...
      },
      "collection": {...}          # free-form: collector settings
    }

Each regime entry carries two hashes: ``sha256`` of the file (catches truncation and edits) and
``content_sha256`` of the arrays (sorted keys, dtype, shape, bytes; independent of zip timestamps).
The dataset's identity (``Dataset.data_hash``, used in fitted-threshold provenance) is the sha256 of
the sorted ``regime:content_sha256`` lines: the same trajectories give the same hash.

A dataset is written atomically: into a temporary sibling folder that is renamed into place once
everything is written and verified. A failed write leaves nothing behind.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import hashlib
import json
import os
import shutil
import tempfile
import zipfile
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from specloco import __version__
from specloco._io import sha256_file
from specloco.errors import SpeclocoError
from specloco.vocab import GAITS as REGIMES  # re-exported as specloco.data.REGIMES

FORMAT = "specloco-expert-data"
FORMAT_VERSION = 1
SIGNAL_PREFIX = "signals/"
_FIXED_KEYS = ("command", "regime", "contacts", "done", "seed")
_MAX_LISTED = 5


class DatasetError(SpeclocoError):
    """A dataset that is missing, corrupted or inconsistent; ``problems`` lists every finding."""

    def __init__(self, message: str, problems: Sequence[str] = ()):
        self.problems = tuple(problems) or (message,)
        if problems:
            listed = "\n".join(f"  - {p}" for p in problems)
            message = f"{message}\n{listed}"
        super().__init__(message)


@dataclasses.dataclass(frozen=True)
class SignalInfo:
    """What one signal column is.

    Attributes:
        name: registry name (``vx``, ``joint_torque``, ...).
        unit: SI unit, ``"1"`` for ratios and indicators.
        shape: shape of one value, ``()`` for scalars.
        kind: ``"step"`` or ``"window"``.
        description: free text.
    """

    name: str
    unit: str = ""
    shape: tuple[int, ...] = ()
    kind: str = "step"
    description: str = ""

    def to_dict(self) -> dict:
        return {"unit": self.unit, "shape": list(self.shape), "kind": self.kind, "description": self.description}


@dataclasses.dataclass(frozen=True)
class RegimeData:
    """All trajectories of one regime.

    Attributes:
        regime: ``walking_trot`` | ``trot`` | ``bound``.
        signals: name -> [N, T, *shape] float32.
        command: [N, T, 3] float32.
        contacts: [N, T, 4] float32 (0/1, FEET order).
        done: [N, T] bool.
        seed: [N] int64.
    """

    regime: str
    signals: Mapping[str, np.ndarray]
    command: np.ndarray
    contacts: np.ndarray
    done: np.ndarray
    seed: np.ndarray

    @property
    def num_trajectories(self) -> int:
        return int(self.done.shape[0])

    @property
    def steps(self) -> int:
        return int(self.done.shape[1])

    def alive(self) -> np.ndarray:
        """[N, T] bool: True up to and including each trajectory's first ``done`` step."""
        before = np.cumsum(self.done, axis=1) - self.done  # dones strictly before t
        return before == 0

    def valid(self, start: int) -> np.ndarray:
        """[N, T] bool: alive and ``t >= start``."""
        mask = self.alive()
        mask[:, : max(0, int(start))] = False
        return mask

    def terminated(self) -> int:
        """Number of trajectories that terminated early."""
        return int(np.any(self.done, axis=1).sum())


@dataclasses.dataclass(frozen=True)
class Dataset:
    """A loaded expert dataset.

    Attributes:
        path: the folder.
        meta: the parsed ``meta.json``.
        signal_info: name -> :class:`SignalInfo`, in file order.
        regimes: regime -> :class:`RegimeData`, in the order walking_trot, trot, bound.
        data_hash: sha256 identifying the arrays (see module docstring).
    """

    path: Path
    meta: Mapping[str, Any]
    signal_info: Mapping[str, SignalInfo]
    regimes: Mapping[str, RegimeData]
    data_hash: str

    def signal_shapes(self) -> dict[str, tuple[int, ...]]:
        return {n: s.shape for n, s in self.signal_info.items()}

    @property
    def signal_window(self) -> int | None:
        """W of the window statistics at collection (``meta.collection``), None if not recorded."""
        collection = self.meta.get("collection") or {}
        w = collection.get("signal_window", (collection.get("env_config") or {}).get("window"))
        return int(w) if w is not None else None

    def regime(self, name: str) -> RegimeData:
        if name not in self.regimes:
            have = ", ".join(self.regimes) or "none"
            raise DatasetError(f"{self.path}: no trajectories of regime {name!r} (the dataset has: {have})")
        return self.regimes[name]


# ------------------------------------------------------------------------------------------
# Hashing and small helpers.


def content_sha256(arrays: Mapping[str, np.ndarray]) -> str:
    """sha256 over the arrays themselves (sorted keys, dtype, shape, bytes): independent of zip metadata."""
    h = hashlib.sha256()
    for key in sorted(arrays):
        a = np.ascontiguousarray(arrays[key])
        h.update(f"{key}|{a.dtype.str}|{a.shape}|".encode())
        h.update(a.tobytes())
    return h.hexdigest()


def data_hash_of(content_hashes: Mapping[str, str]) -> str:
    """sha256 of the sorted ``regime:content_sha256`` lines."""
    text = "\n".join(f"{r}:{h}" for r, h in sorted(content_hashes.items()))
    return hashlib.sha256(text.encode()).hexdigest()


def _first_index(mask: np.ndarray) -> tuple[int, ...]:
    return tuple(int(i) for i in np.argwhere(mask)[0])


def _where(idx: tuple[int, ...]) -> str:
    parts = []
    if len(idx) >= 1:
        parts.append(f"trajectory {idx[0]}")
    if len(idx) >= 2:
        parts.append(f"step {idx[1]}")
    if len(idx) >= 3:
        parts.append(f"component {list(idx[2:]) if len(idx) > 3 else idx[2]}")
    return ", ".join(parts)


def _listed(values: Sequence) -> str:
    values = list(values)
    head = ", ".join(str(v) for v in values[:_MAX_LISTED])
    return head + (f", ... ({len(values)} in all)" if len(values) > _MAX_LISTED else "")


def _fmt_shape(shape) -> str:
    return "(" + ", ".join(str(s) for s in shape) + ("," if len(shape) == 1 else "") + ")"


# ------------------------------------------------------------------------------------------
# Checks shared by the writer (in memory) and the validator (on disk).


def _check_arrays(
    label: str,
    regime: str,
    arrays: Mapping[str, np.ndarray],
    signals: Mapping[str, SignalInfo],
    n_expected: int | None,
    t_expected: int | None,
    band: Sequence[float] | None = None,
) -> list[str]:
    """Problems with one regime's arrays (``label`` names the file in messages)."""
    problems: list[str] = []
    if "done" not in arrays:
        problems.append(f"{label}: array 'done' is missing")
        return problems
    done = arrays["done"]
    if done.ndim != 2:
        problems.append(f"{label}: 'done' has shape {_fmt_shape(done.shape)}; expected [N_traj, T]")
        return problems
    n, t = done.shape
    if n_expected is not None and n != n_expected:
        problems.append(f"{label}: {n} trajectories, but meta.json says {n_expected}")
    if t_expected is not None and t != t_expected:
        problems.append(f"{label}: {t} steps per trajectory, but meta.json says {t_expected}")
    if done.dtype != np.bool_:
        problems.append(f"{label}: 'done' has dtype {done.dtype}; expected bool")
    if n == 0 or t == 0:
        problems.append(f"{label}: no samples (shape {_fmt_shape(done.shape)})")

    def check_shape(key: str, expected: tuple[int, ...], what: str) -> bool:
        if key not in arrays:
            problems.append(f"{label}: {what} is missing")
            return False
        got = arrays[key].shape
        if tuple(got) != tuple(expected):
            problems.append(
                f"{label}: {what} has shape {_fmt_shape(got)}; expected {_fmt_shape(expected)} "
                f"([N_traj, T, ...] with N_traj={n}, T={t})"
            )
            return False
        return True

    def check_finite(key: str, what: str) -> None:
        a = arrays[key]
        if not np.issubdtype(a.dtype, np.number):
            problems.append(f"{label}: {what} has dtype {a.dtype}; expected a float array")
            return
        bad = ~np.isfinite(a)
        if bad.any():
            count = int(bad.sum())
            idx = _first_index(bad)
            rows = sorted({int(i) for i in np.argwhere(bad)[:, 0]})
            problems.append(
                f"{label}: {what} has {count} NaN/inf value(s), first at {_where(idx)} "
                f"(trajectories: {_listed(rows)})"
            )

    for name, info in signals.items():
        key = SIGNAL_PREFIX + name
        what = f"signal {name!r}"
        if check_shape(key, (n, t, *info.shape), what):
            check_finite(key, what)
    extra = sorted(k[len(SIGNAL_PREFIX):] for k in arrays if k.startswith(SIGNAL_PREFIX))
    extra = [e for e in extra if e not in signals]
    if extra:
        problems.append(f"{label}: signal(s) {extra} are stored but not described in meta.json['signals']")
    unknown = sorted(k for k in arrays if not k.startswith(SIGNAL_PREFIX) and k not in _FIXED_KEYS)
    if unknown:
        problems.append(f"{label}: unexpected array(s) {unknown}")

    if "command" in arrays:
        cmd = arrays["command"]
        if cmd.shape == (n, 3):
            check_finite("command", "'command'")
        elif check_shape("command", (n, t, 3), "'command'"):
            check_finite("command", "'command'")
        if band is not None and cmd.shape[:1] == (n,) and cmd.ndim >= 2 and cmd.shape[-1] == 3:
            lo, hi = float(band[0]), float(band[1])
            vx = np.abs(cmd[..., 0].reshape(n, -1))
            out = np.any((vx < lo - 1e-6) | (vx > hi + 1e-6), axis=1)
            if out.any():
                rows = [int(i) for i in np.flatnonzero(out)]
                problems.append(
                    f"{label}: commanded |vx| of trajectory(ies) {_listed(rows)} lies outside the regime's "
                    f"band [{lo}, {hi}] (e.g. {float(vx[rows[0]].max()):.3f} m/s in trajectory {rows[0]})"
                )
    else:
        problems.append(f"{label}: array 'command' is missing")
    if check_shape("contacts", (n, t, 4), "'contacts'"):
        check_finite("contacts", "'contacts'")
        c = arrays["contacts"]
        if np.issubdtype(c.dtype, np.number):
            bad = np.isfinite(c) & (c != 0) & (c != 1)
            if bad.any():
                first = _where(_first_index(bad))
                problems.append(f"{label}: 'contacts' holds values other than 0/1, first at {first}")
    if check_shape("regime", (n,), "'regime'"):
        reg = arrays["regime"].astype(str)
        wrong = [int(i) for i in np.flatnonzero(reg != regime)]
        if wrong:
            found = sorted(set(reg[wrong].tolist()))
            problems.append(
                f"{label}: 'regime' is {found} for trajectory(ies) {_listed(wrong)}, "
                f"but the file holds regime {regime!r}"
            )
    check_shape("seed", (n,), "'seed'")
    return problems


def _parse_signals(raw: Any, label: str, problems: list[str]) -> dict[str, SignalInfo]:
    out: dict[str, SignalInfo] = {}
    if not isinstance(raw, Mapping) or not raw:
        problems.append(f"{label}: 'signals' must be a non-empty mapping of signal name to unit/shape")
        return out
    for name, spec in raw.items():
        if not isinstance(spec, Mapping):
            problems.append(f"{label}: signals.{name} must be a mapping with unit/shape")
            continue
        shape = spec.get("shape", [])
        if not isinstance(shape, (list, tuple)) or not all(isinstance(s, int) and s > 0 for s in shape):
            problems.append(f"{label}: signals.{name}.shape must be a list of positive integers, got {shape!r}")
            continue
        out[str(name)] = SignalInfo(
            str(name), str(spec.get("unit", "")), tuple(shape), str(spec.get("kind", "step")),
            str(spec.get("description", "")),
        )
    return out


def _read_meta(path: Path) -> dict:
    meta_path = path / "meta.json"
    if not path.is_dir():
        raise DatasetError(f"{path}: not a dataset folder (it does not exist or is not a directory)")
    if not meta_path.is_file():
        raise DatasetError(f"{path}: meta.json is missing (is this a specloco dataset folder?)")
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise DatasetError(f"{meta_path}: cannot read: {exc}") from None
    except json.JSONDecodeError as exc:
        raise DatasetError(f"{meta_path}: not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})") from None
    if not isinstance(meta, dict):
        raise DatasetError(f"{meta_path}: the top level must be a JSON object")
    if meta.get("format") != FORMAT:
        raise DatasetError(f"{meta_path}: 'format' is {meta.get('format')!r}; expected {FORMAT!r}")
    if meta.get("format_version") != FORMAT_VERSION:
        raise DatasetError(
            f"{meta_path}: unsupported format_version {meta.get('format_version')!r} "
            f"(this specloco reads {FORMAT_VERSION})"
        )
    return meta


def _read_npz(file: Path, label: str, keys: Sequence[str] | None = None) -> dict[str, np.ndarray]:
    """All arrays of ``file``, or only ``keys`` plus the fixed arrays."""
    try:
        with np.load(file, allow_pickle=False) as z:
            names = [k for k in z.files if keys is None or k in keys or k in _FIXED_KEYS]
            return {k: z[k] for k in names}
    except FileNotFoundError:
        raise DatasetError(f"{label}: file is missing") from None
    except (zipfile.BadZipFile, EOFError, OSError, ValueError, KeyError) as exc:
        raise DatasetError(f"{label}: cannot be read (truncated or not a .npz file): {exc}") from None


# ------------------------------------------------------------------------------------------
# Reading and validating.


def _load(path: str | os.PathLike, signals: Sequence[str] | None) -> tuple[Dataset | None, list[str]]:
    path = Path(path)
    meta = _read_meta(path)
    label = str(path / "meta.json")
    problems: list[str] = []
    info = _parse_signals(meta.get("signals"), label, problems)
    regimes_meta = meta.get("regimes")
    if not isinstance(regimes_meta, Mapping) or not regimes_meta:
        problems.append(f"{label}: 'regimes' must be a non-empty mapping of regime to file info")
        regimes_meta = {}
    if signals is not None:
        missing = [s for s in signals if s not in info]
        if missing:
            problems.append(f"{label}: signal(s) {missing} are not in this dataset")
        wanted = {s: info[s] for s in signals if s in info}
    else:
        wanted = info
    loaded: dict[str, RegimeData] = {}
    hashes: dict[str, str] = {}
    for regime, rmeta in regimes_meta.items():
        if regime not in REGIMES:
            problems.append(f"{label}: unknown regime {regime!r}; valid: {', '.join(REGIMES)}")
            continue
        if not isinstance(rmeta, Mapping) or "file" not in rmeta:
            problems.append(
                f"{label}: regimes.{regime} must be a mapping with 'file', 'sha256', 'trajectories', 'steps'"
            )
            continue
        file = path / str(rmeta["file"])
        flabel = str(file)
        if not file.is_file():
            problems.append(f"{flabel}: file is missing (listed in meta.json for regime {regime!r})")
            continue
        digest = sha256_file(file)
        if rmeta.get("sha256") != digest:
            problems.append(
                f"{flabel}: sha256 {digest[:12]}… differs from meta.json's {str(rmeta.get('sha256'))[:12]}… "
                "(the file was changed or truncated after it was written)"
            )
        try:
            keys = None if signals is None else [SIGNAL_PREFIX + s for s in wanted]
            arrays = _read_npz(file, flabel, keys)
        except DatasetError as exc:
            problems.extend(exc.problems)
            continue
        band = rmeta.get("band")
        band = band if isinstance(band, (list, tuple)) and len(band) == 2 else None
        found = _check_arrays(flabel, regime, arrays, wanted, rmeta.get("trajectories"), rmeta.get("steps"), band)
        if signals is not None:
            found = [p for p in found if "stored but not described" not in p]
        problems.extend(found)
        if found:
            continue
        stored = rmeta.get("content_sha256")
        if signals is None:
            content = content_sha256(arrays)
            if stored is not None and stored != content:
                problems.append(f"{flabel}: the arrays' content_sha256 differs from meta.json's")
                continue
            hashes[regime] = content
        else:
            hashes[regime] = str(stored or digest)
        cmd = arrays["command"].astype(np.float32)
        n, t = arrays["done"].shape
        if cmd.ndim == 2:
            cmd = np.broadcast_to(cmd[:, None, :], (n, t, 3)).copy()
        loaded[regime] = RegimeData(
            regime=regime,
            signals={s: arrays[SIGNAL_PREFIX + s].astype(np.float32, copy=False) for s in wanted},
            command=cmd,
            contacts=arrays["contacts"].astype(np.float32, copy=False),
            done=arrays["done"].astype(bool, copy=False),
            seed=arrays["seed"].astype(np.int64, copy=False),
        )
    if problems:
        return None, problems
    ordered = {r: loaded[r] for r in REGIMES if r in loaded}
    return Dataset(path, meta, info, ordered, data_hash_of(hashes)), []


def load_dataset(path: str | os.PathLike, signals: Sequence[str] | None = None) -> Dataset:
    """Read and check an expert dataset.

    Args:
        path: the dataset folder.
        signals: load only these signals (default: all). The fixed arrays are always loaded.

    Returns:
        The :class:`Dataset`; every array has been checked for shape, dtype and NaN/inf, each file's
        sha256 against meta.json, and each trajectory's regime against its file.

    Raises:
        DatasetError: listing every problem found (file, signal, trajectory, step).
    """
    dataset, problems = _load(path, signals)
    if problems:
        raise DatasetError(f"{path}: the dataset is invalid ({len(problems)} problem(s)); collect it again "
                           f"(specloco collect ... --out {path} --force) or restore it from a backup", problems)
    assert dataset is not None
    return dataset


def validate_dataset(path: str | os.PathLike) -> Dataset:
    """Check a dataset completely (all signals); same checks and errors as :func:`load_dataset`."""
    return load_dataset(path)


def summarize_dataset(ds: Dataset) -> list[dict[str, Any]]:
    """One row per regime: trajectories, steps, terminated count, commanded vx range."""
    rows = []
    for r, d in ds.regimes.items():
        vx = d.command[..., 0]
        rows.append({
            "regime": r, "trajectories": d.num_trajectories, "steps": d.steps, "terminated": d.terminated(),
            "vx_cmd_min": float(vx.min()), "vx_cmd_max": float(vx.max()),
        })
    return rows


# ------------------------------------------------------------------------------------------
# Writing.


def build_meta(
    signals: Mapping[str, SignalInfo],
    regimes: Mapping[str, RegimeData],
    *,
    expert: Mapping[str, Any],
    setting: str | None = None,
    model: Mapping[str, Any] | None = None,
    bands: Mapping[str, Sequence[float]] | None = None,
    seeds: Mapping[str, int] | None = None,
    collection: Mapping[str, Any] | None = None,
    control_dt: float = 0.02,
) -> dict[str, Any]:
    """The ``meta.json`` content (without the per-file sha256, which the writer fills in)."""
    steps = {d.steps for d in regimes.values()}
    meta: dict[str, Any] = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "specloco_version": __version__,
        "created": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "control_dt": control_dt,
        "steps": steps.pop() if len(steps) == 1 else None,
        "expert": dict(expert),
        "setting": setting,
        "model": dict(model or {}),
        "signals": {n: s.to_dict() for n, s in signals.items()},
        "regimes": {},
        "collection": dict(collection or {}),
    }
    for r, d in regimes.items():
        cmd = d.command if d.command.ndim == 2 else d.command[:, 0, :]
        entry: dict[str, Any] = {
            "file": f"{r}.npz", "trajectories": d.num_trajectories, "steps": d.steps,
            "terminated": d.terminated(),
            "commands": [[round(float(x), 6) for x in row] for row in cmd],
        }
        if bands and r in bands:
            entry["band"] = [float(bands[r][0]), float(bands[r][1])]
        if seeds and r in seeds:
            entry["seed"] = int(seeds[r])
        meta["regimes"][r] = entry
    return meta


def _arrays_of(d: RegimeData) -> dict[str, np.ndarray]:
    out = {SIGNAL_PREFIX + n: np.asarray(v, np.float32) for n, v in d.signals.items()}
    out["command"] = np.asarray(d.command, np.float32)
    out["regime"] = np.full((d.num_trajectories,), d.regime)
    out["contacts"] = np.asarray(d.contacts, np.float32)
    out["done"] = np.asarray(d.done, bool)
    out["seed"] = np.asarray(d.seed, np.int64)
    return out


def write_dataset(
    path: str | os.PathLike,
    regimes: Mapping[str, RegimeData],
    meta: Mapping[str, Any],
    *,
    overwrite: bool = False,
) -> Path:
    """Write a dataset folder atomically and verify it by reading it back.

    Args:
        path: the folder to create.
        regimes: regime -> data (each ``RegimeData.regime`` must equal its key).
        meta: from :func:`build_meta`; ``file``/``sha256`` entries are filled in here.
        overwrite: replace an existing dataset folder (the old one is removed only after the new
            one is complete).

    Raises:
        DatasetError: bad arrays (nothing is written), or ``path`` exists and is not empty.
    """
    path = Path(path)
    if path.exists() and not overwrite and (not path.is_dir() or any(path.iterdir())):
        raise DatasetError(f"{path}: already exists; choose another --out or pass --force to replace it")
    meta = json.loads(json.dumps(meta))  # a plain, private copy
    signals = _parse_signals(meta.get("signals"), "meta", [])
    problems: list[str] = []
    for r, d in regimes.items():
        if r not in REGIMES or d.regime != r:
            problems.append(f"regime {r!r} (data says {d.regime!r}): must be one of {', '.join(REGIMES)}")
            continue
        band = meta.get("regimes", {}).get(r, {}).get("band")
        problems += _check_arrays(f"{r}.npz", r, _arrays_of(d), signals, None, None, band)
    if problems:
        raise DatasetError("refusing to write an invalid dataset (nothing was written)", problems)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"))
    try:
        for r, d in regimes.items():
            file = tmp / f"{r}.npz"
            with open(file, "wb") as fh:
                np.savez_compressed(fh, **_arrays_of(d))
            entry = meta.setdefault("regimes", {}).setdefault(r, {})
            entry["file"] = file.name
            entry["sha256"] = sha256_file(file)
            entry["content_sha256"] = content_sha256(_arrays_of(d))
        (tmp / "meta.json").write_text(json.dumps(meta, indent=1, allow_nan=False) + "\n", encoding="utf-8")
        load_dataset(tmp)  # verify before publishing
        if path.exists():
            trash = Path(tempfile.mkdtemp(dir=path.parent, prefix=f".{path.name}.", suffix=".old"))
            os.replace(path, trash / "old")
            os.replace(tmp, path)
            shutil.rmtree(trash, ignore_errors=True)
        else:
            os.replace(tmp, path)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return path

