#!/usr/bin/env bash
# The results campaign's device command (docs/gpu.md, "The results campaign"), run at the repo root:
#
#   bash scripts/gpu_run.sh              # GPU machine: image facts, offline install, next job -> $OUT
#   bash scripts/gpu_run.sh --rehearse   # CPU: the same path, smoke preset, a temp ledger
#
# Extra arguments go to `specloco campaign next` (e.g. --job mg/human/0, --time-budget 300).
# Everything it prints is also in $OUT/gpu_run.log; the ledger entry comes back as
# $OUT/ledger-<setting>-<method>-<seed>.tar.gz (put it into results/ with `specloco campaign unpack`),
# the figures for sizing the next call as $OUT/campaign.json, the image facts as $OUT/image-facts.txt.
# The orchestration is Python (src/specloco/campaign/); this script only installs and calls it.
set -uo pipefail

REHEARSE=0
if [[ "${1:-}" == "--rehearse" ]]; then REHEARSE=1; shift; fi
OUT="${OUT:-$(mktemp -d -t specloco-out.XXXXXX)}"
mkdir -p "$OUT"
exec > >(tee -a "$OUT/gpu_run.log") 2>&1
export PYTHONUNBUFFERED=1
PY="${PYTHON:-python3}"
now() { date +%s.%N; }
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }
T0=$(now)

echo "== image facts ($(date -u +%FT%TZ))"
{
  echo "python: $($PY -c 'import sys; print(sys.version.split()[0], sys.executable)')"
  echo "uname: $(uname -srm)"; echo "cpus: $(nproc)"
  echo "-- nvidia-smi"; nvidia-smi 2>&1 || echo "nvidia-smi: not available"
  echo "-- pip list"; $PY -m pip list --disable-pip-version-check 2>&1
} > "$OUT/image-facts.txt"
head -3 "$OUT/image-facts.txt"
grep -E '^(jax|jaxlib|jax-cuda[0-9]+-(plugin|pjrt)|numpy|scipy|flax|optax|orbax-checkpoint|chex|etils|absl-py|brax|mujoco[a-z-]*|setuptools|pip) ' \
  "$OUT/image-facts.txt" || true
grep -E 'Driver Version|NVIDIA [A-Z][0-9]+' "$OUT/image-facts.txt" | head -3 || true

echo "== offline install"
T1=$(now)
SITE="${SPECLOCO_SITE:-$PWD/.device-site}"  # ignored, so a warm machine keeps it
if [[ -f wheelhouse/requirements.txt ]]; then
  if [[ -f "$SITE/.installed" ]] && cmp -s wheelhouse/requirements.txt "$SITE/.installed"; then
    echo "already installed in $SITE (a warm machine)"
  else
    rm -rf "$SITE"
    $PY -m pip install --quiet --disable-pip-version-check --no-index --find-links wheelhouse --no-deps \
      --no-compile --no-cache-dir --target "$SITE" -r wheelhouse/requirements.txt \
      || { echo "error: the offline install from wheelhouse/ failed (make wheelhouse here, carry it)"; exit 3; }
    cp wheelhouse/requirements.txt "$SITE/.installed"
  fi
  export PYTHONPATH="$SITE:$PWD/src${PYTHONPATH:+:$PYTHONPATH}"
  # specloco itself: editable when the image's setuptools can build it offline, else from src/ on the path
  $PY -m pip install --quiet --disable-pip-version-check --no-index --no-deps --no-build-isolation -e . \
    >/dev/null 2>&1 || echo "note: pip install -e . failed offline; specloco runs from src/ on PYTHONPATH"
elif [[ $REHEARSE == 1 ]]; then
  echo "no wheelhouse/ (make wheelhouse): the rehearsal uses the current environment"
else
  echo "error: no wheelhouse/requirements.txt: run \`make wheelhouse\` here and carry [\"wheelhouse\"]"; exit 3
fi
INSTALL_S=$(since "$T1")
echo "install: ${INSTALL_S} s"

echo "== device check"
if [[ $REHEARSE == 0 ]]; then
  # the image's CUDA jax is newer than pyproject's range; specloco.train.compat bridges it
  export SPECLOCO_ALLOW_UNSUPPORTED=1 JAX_PLATFORMS="${JAX_PLATFORMS:-}"
  export JAX_COMPILATION_CACHE_DIR="${JAX_COMPILATION_CACHE_DIR:-$PWD/.cache/jax}"
fi
$PY - <<'PY' || { echo "error: jax failed to start"; exit 4; }
import jax
import brax, mujoco, mujoco.mjx  # noqa: F401  (the wheelhouse's packages import)
print("jax", jax.__version__, "backend", jax.default_backend(), jax.devices(), "| brax", brax.__version__,
      "| mujoco", mujoco.__version__)
PY
if [[ $REHEARSE == 0 ]]; then
  $PY -c 'import jax, sys; sys.exit(0 if jax.default_backend() == "gpu" else 1)' \
    || { echo "error: jax sees no GPU; nothing trained"; exit 4; }
fi

echo "== campaign next"
ARGS=(--out "$OUT")
[[ $REHEARSE == 1 ]] && ARGS+=(--rehearse)
SPECLOCO_INSTALL_S="$INSTALL_S" $PY -m specloco campaign next "${ARGS[@]}" "$@"
RC=$?
echo "== done: exit $RC, $(since "$T0") s in all; files in $OUT:"
ls -la "$OUT"
exit $RC
