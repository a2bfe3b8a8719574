"""The results ledger: ``results/<setting>/<method>/<seed>/``, one whole entry per trained policy.

An entry holds::

    config.yaml          the training run's resolved config (train / env / reward / versions)
    run.json             the training run's state: status (complete | budget), steps reached, segments
    metrics.csv          the training run's evaluations, one row per brax evaluation
    policy.msgpack       the trained policy (normaliser + policy parameters + meta)
    eval/metrics.json    the full-protocol evaluation (``specloco evaluate``'s EvalResult)
    eval/metrics.csv     the same, one row per speed
    provenance.json      device, driver / CUDA, package versions, commit, wall time per phase,
                         env steps reached, steps/s, peak GPU memory

An entry is a whole result or absent: :func:`write_entry` assembles it in a hidden temp folder beside
its place and renames it there in one step, so a crash or a killed command leaves no partial entry
(only a ``.tmp-*`` folder, which readers ignore and the next write removes). The entry folder is a
run directory too: ``specloco evaluate --policy results/mg/heuristic/0`` re-evaluates it.

An entry made on another machine (a cluster node, an offline GPU box) travels as one tar file
(:func:`pack_entry`) and is put into the repository's ledger with :func:`unpack_entry`, atomically as well.
Nothing here imports JAX.
"""

from __future__ import annotations

import json
import os
import shutil
import tarfile
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from specloco._io import atomic_write, default_mode
from specloco.campaign.errors import CampaignError

ENTRY_FILES: tuple[str, ...] = ("config.yaml", "run.json", "metrics.csv", "policy.msgpack", "eval/metrics.json",
                                "eval/metrics.csv", "provenance.json")
"""The files a whole entry has (``provenance.json`` is written last)."""

PROVENANCE = "provenance.json"
TMP_PREFIX = ".tmp-"


def is_whole(entry: str | os.PathLike) -> bool:
    """True when ``entry`` holds every file of :data:`ENTRY_FILES`."""
    entry = Path(entry)
    return entry.is_dir() and all((entry / f).is_file() for f in ENTRY_FILES)


def entries(root: str | os.PathLike) -> list[Path]:
    """The whole entries under a ledger ``root``, sorted (``<setting>/<method>/<seed>`` folders)."""
    root = Path(root)
    if not root.is_dir():
        return []
    return sorted(p for p in root.glob("*/*/*") if not any(part.startswith(".") for part in p.relative_to(root).parts)
                  and is_whole(p))


def read_provenance(entry: str | os.PathLike) -> dict[str, Any]:
    """An entry's ``provenance.json`` (CampaignError if unreadable)."""
    path = Path(entry) / PROVENANCE
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as err:
        raise CampaignError(f"cannot read {path}: {err}") from None
    if not isinstance(doc, dict):
        raise CampaignError(f"{path}: expected a JSON object")
    return doc


def _check_key(key: str) -> tuple[str, str, str]:
    parts = key.split("/")
    if len(parts) != 3 or any(not p or p.startswith(".") or p in ("..",) for p in parts):
        raise CampaignError(f"ledger key {key!r}: expected <setting>/<method>/<seed>")
    return parts[0], parts[1], parts[2]


def write_entry(root: str | os.PathLike, key: str, files: Mapping[str, str | os.PathLike],
                provenance: Mapping[str, Any], *, replace: bool = False) -> Path:
    """Assemble the entry ``key`` from ``files`` (entry-relative name -> source file) and ``provenance``,
    then move it into place in one rename.

    Raises:
      CampaignError: a file of :data:`ENTRY_FILES` missing from ``files``, a source missing, or the
        entry already there (and not ``replace``).
    """
    _check_key(key)
    root = Path(root)
    dest = root / key
    needed = [f for f in ENTRY_FILES if f != PROVENANCE]
    missing = [f for f in needed if f not in files]
    if missing:
        raise CampaignError(f"ledger entry {key}: no source for {missing}")
    for name, src in files.items():
        if not Path(src).is_file():
            raise CampaignError(f"ledger entry {key}: {name} source {src} does not exist")
    if dest.exists() and not replace:
        raise CampaignError(f"ledger entry {dest} exists already; a whole entry is never overwritten "
                            "(remove it first to redo the job)")
    dest.parent.mkdir(parents=True, exist_ok=True)
    _clean_tmp(dest.parent)
    tmp = Path(tempfile.mkdtemp(prefix=f"{TMP_PREFIX}{dest.name}-", dir=dest.parent))
    try:
        for name, src in files.items():
            target = tmp / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(src, target)
        (tmp / PROVENANCE).write_text(json.dumps(dict(provenance), indent=2, sort_keys=False) + "\n",
                                      encoding="utf-8")
        os.chmod(tmp, default_mode(directory=True))
        if dest.exists():  # replace: the old entry goes aside first, then the new one takes its place
            old = dest.parent / f"{TMP_PREFIX}{dest.name}-old"
            shutil.rmtree(old, ignore_errors=True)
            dest.rename(old)
            tmp.rename(dest)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(dest)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return dest


def _clean_tmp(folder: Path) -> None:
    for p in folder.glob(f"{TMP_PREFIX}*"):
        shutil.rmtree(p, ignore_errors=True)


def pack_name(key: str) -> str:
    """The tar file an entry travels as: ``ledger-<setting>-<method>-<seed>.tar.gz``."""
    return "ledger-" + "-".join(_check_key(key)) + ".tar.gz"


def pack_entry(root: str | os.PathLike, key: str, out_dir: str | os.PathLike) -> Path:
    """Write the entry ``key`` as ``out_dir/<pack_name>`` (members ``<setting>/<method>/<seed>/...``),
    through a temp file and a rename."""
    entry = Path(root) / key
    if not is_whole(entry):
        raise CampaignError(f"{entry} is not a whole ledger entry; nothing packed")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    def write(fh) -> None:
        with tarfile.open(fileobj=fh, mode="w:gz") as tar:
            for name in ENTRY_FILES:
                tar.add(entry / name, arcname=f"{key}/{name}")

    return atomic_write(out_dir / pack_name(key), write, binary=True)


def unpack_entry(pack: str | os.PathLike, root: str | os.PathLike, *, replace: bool = False) -> Path:
    """Put the entry of a :func:`pack_entry` file into the ledger at ``root`` (whole, in one rename).

    Raises:
      CampaignError: not a ledger pack (members outside one ``<setting>/<method>/<seed>/`` folder, or
        not the entry's files), an incomplete pack, or the entry already there (and not ``replace``).
    """
    pack = Path(pack)
    try:
        tar = tarfile.open(pack, "r:gz")
    except (OSError, tarfile.TarError) as err:
        raise CampaignError(f"cannot read the ledger pack {pack}: {err}") from None
    with tar, tempfile.TemporaryDirectory(prefix=".unpack-", dir=Path(root).parent if Path(root).exists() else None) \
            as tmpdir:
        members = tar.getmembers()
        keys = {"/".join(m.name.split("/")[:3]) for m in members}
        if len(keys) != 1:
            raise CampaignError(f"{pack}: expected the files of one entry, found folders {sorted(keys)}")
        key = keys.pop()
        _check_key(key)
        names = {m.name[len(key) + 1:] for m in members if m.isfile()}
        bad = [m.name for m in members if not (m.isfile() or m.isdir()) or m.name[len(key) + 1:] not in
               set(ENTRY_FILES) | {"eval", ""}]
        if bad or set(ENTRY_FILES) - names:
            raise CampaignError(f"{pack}: not a whole ledger entry (unexpected {bad}, missing "
                                f"{sorted(set(ENTRY_FILES) - names)})")
        src = Path(tmpdir)
        for m in members:
            if m.isfile():
                target = src / m.name[len(key) + 1:]
                target.parent.mkdir(parents=True, exist_ok=True)
                with tar.extractfile(m) as fh, open(target, "wb") as out:
                    shutil.copyfileobj(fh, out)
        provenance = json.loads((src / PROVENANCE).read_text(encoding="utf-8"))
        files = {name: src / name for name in ENTRY_FILES if name != PROVENANCE}
        return write_entry(root, key, files, provenance, replace=replace)
