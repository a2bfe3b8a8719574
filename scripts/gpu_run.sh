#!/usr/bin/env bash
# One job of the results campaign on a GPU machine (docs/gpu.md, "The results campaign"), run at the
# repository root of a checkout or a copied tree:
#
#   bash scripts/gpu_run.sh OUTDIR              # GPU: machine facts, install, the plan's next job -> OUTDIR
#   bash scripts/gpu_run.sh --rehearse OUTDIR   # CPU: the same path, smoke preset, a temp ledger (~2 min)
#   bash scripts/gpu_run.sh                     # OUTDIR defaults to runs/gpu-run-<UTC time>/
#
# Arguments after OUTDIR go to `specloco campaign next` (e.g. --job mg/human/0, --time-budget 300).
#
# Install: with a wheelhouse/ folder (`make wheelhouse` on a machine with network; docs/gpu.md,
# "An air-gapped GPU node"), its wheels are installed offline into .cache/offline-site/ beside the
# Python environment's own CUDA jax; without one, the current environment must hold specloco's
# dependencies (e.g. `pip install --no-deps -r requirements/lock-cuda12.txt`).
#
# OUTDIR receives gpu_run.log (everything printed), machine-facts.txt (Python, pip list, nvidia-smi),
# campaign.json (phase times, compile time, steps/s, a suggested budget for the next job) and
# ledger-<setting>-<method>-<seed>.tar.gz: the ledger entry as one file, for `specloco campaign unpack`
# on the machine that holds the repository. All files sit in OUTDIR itself (no subfolders).
# The orchestration is Python (src/specloco/campaign/); this script only installs and calls it.
# A copied tree without .git: set SPECLOCO_COMMIT=<git rev-parse HEAD> so the entry records the commit.
set -uo pipefail

usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; }
REHEARSE=0
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then usage; exit 0; fi
if [[ "${1:-}" == "--rehearse" ]]; then REHEARSE=1; shift; fi
if [[ $# -gt 0 && "$1" != -* ]]; then
  OUTDIR="$1"; shift
else
  OUTDIR="runs/gpu-run-$(date -u +%Y%m%dT%H%M%SZ)"
fi
mkdir -p "$OUTDIR" || { echo "error: cannot create the output folder $OUTDIR" >&2; exit 2; }
OUTDIR="$(cd "$OUTDIR" && pwd -P)"
exec > >(tee -a "$OUTDIR/gpu_run.log") 2>&1
export PYTHONUNBUFFERED=1
PY="${PYTHON:-python3}"
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
T0=$(now)
echo "output folder: $OUTDIR"

echo "== machine facts ($(date -u +%FT%TZ))"
{
  echo "python: $($PY -c 'import sys; print(sys.version.split()[0], sys.executable)')"
  echo "uname: $(uname -srm)"; echo "cpus: $(nproc)"
  echo "-- nvidia-smi"; nvidia-smi 2>&1 || echo "nvidia-smi: not available"
  echo "-- pip list"; $PY -m pip list --disable-pip-version-check 2>&1
} > "$OUTDIR/machine-facts.txt"
head -3 "$OUTDIR/machine-facts.txt"
grep -E '^(jax|jaxlib|jax-cuda[0-9]+-(plugin|pjrt)|numpy|scipy|flax|optax|orbax-checkpoint|chex|etils|absl-py|brax|mujoco[a-z-]*|setuptools|pip) ' \
  "$OUTDIR/machine-facts.txt" || true
grep -E 'Driver Version|NVIDIA [A-Z][0-9]+' "$OUTDIR/machine-facts.txt" | head -3 || true

echo "== install"
T1=$(now)
SITE="${SPECLOCO_SITE:-$PWD/.cache/offline-site}"  # ignored; a second run on the same machine reuses it
if [[ -f wheelhouse/requirements.txt ]]; then
  if [[ -f "$SITE/.installed" ]] && cmp -s wheelhouse/requirements.txt "$SITE/.installed"; then
    echo "already installed in $SITE"
  else
    rm -rf "$SITE"
    $PY -m pip install --quiet --disable-pip-version-check --no-index --find-links wheelhouse --no-deps \
      --no-compile --no-cache-dir --target "$SITE" -r wheelhouse/requirements.txt \
      || { echo "error: the offline install from wheelhouse/ failed (rebuild it with \`make wheelhouse\` for this Python)"; exit 3; }
    cp wheelhouse/requirements.txt "$SITE/.installed"
  fi
  export PYTHONPATH="$SITE:$PWD/src${PYTHONPATH:+:$PYTHONPATH}"
  # specloco itself: editable when setuptools can build it offline, else from src/ on the path
  $PY -m pip install --quiet --disable-pip-version-check --no-index --no-deps --no-build-isolation -e . \
    >/dev/null 2>&1 || echo "note: pip install -e . failed offline; specloco runs from src/ on PYTHONPATH"
else
  echo "no wheelhouse/: using the current Python environment ($PY)"
  export PYTHONPATH="$PWD/src${PYTHONPATH:+:$PYTHONPATH}"
fi
INSTALL_S=$(since "$T1")
echo "install: ${INSTALL_S} s"

echo "== jax check"
if [[ $REHEARSE == 0 ]]; then
  # A preinstalled CUDA jax may be newer than pyproject's range (specloco.train.compat bridges brax):
  # a version warning, not an error, unless the caller set the variable otherwise.
  export SPECLOCO_ALLOW_UNSUPPORTED="${SPECLOCO_ALLOW_UNSUPPORTED:-1}"
  export JAX_COMPILATION_CACHE_DIR="${JAX_COMPILATION_CACHE_DIR:-$PWD/.cache/jax}"
fi
$PY - <<'PY' || { echo "error: jax, brax or MuJoCo failed to import (see above)"; exit 4; }
import jax
import brax, mujoco, mujoco.mjx  # noqa: F401  (the training stack imports)
print("jax", jax.__version__, "backend", jax.default_backend(), jax.devices(), "| brax", brax.__version__,
      "| mujoco", mujoco.__version__)
PY
if [[ $REHEARSE == 0 ]]; then
  $PY -c 'import jax, sys; sys.exit(0 if jax.default_backend() == "gpu" else 1)' \
    || { echo "error: jax sees no GPU (JAX_PLATFORMS='${JAX_PLATFORMS:-}'; leave it unset or set it to cuda," \
              "and install the CUDA jax); nothing trained"; exit 4; }
fi

echo "== campaign next"
ARGS=(--out "$OUTDIR")
[[ $REHEARSE == 1 ]] && ARGS+=(--rehearse)
SPECLOCO_INSTALL_S="$INSTALL_S" $PY -m specloco campaign next "${ARGS[@]}" "$@"
RC=$?
echo "== done: exit $RC, $(since "$T0") s in all; files in $OUTDIR:"
ls -la "$OUTDIR"
exit $RC
