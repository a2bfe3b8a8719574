"""Expert datasets: the on-disk format, its reader/validator, and collection from an expert.

Public API::

    from specloco.data import load_dataset, validate_dataset, write_dataset, DatasetError
    ds = load_dataset("data/scripted-mg")       # Dataset: .regimes[r].signals[name] -> [N, T, *shape]

The format is documented in :mod:`specloco.data.dataset`; collection (``specloco collect``) lives in
:mod:`specloco.data.collect`, which imports the env lazily so reading data never needs MJX. The names
load on first use (:mod:`specloco._lazy`), so importing a submodule stays cheap.
"""

from typing import TYPE_CHECKING

from specloco._lazy import lazy_exports

if TYPE_CHECKING:  # the public names: read by lazy_exports, loaded on first use
    from specloco.data.dataset import (
        FORMAT, FORMAT_VERSION, REGIMES, Dataset, DatasetError, RegimeData, SignalInfo, build_meta, content_sha256,
        data_hash_of, load_dataset, summarize_dataset, validate_dataset, write_dataset,
    )

__all__, __getattr__, __dir__ = lazy_exports(__name__, __file__)
