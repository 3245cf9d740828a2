#!/usr/bin/env bash
# Idempotent set-up on a fresh machine: a virtualenv with SwarmAtlas and its dev tools (.venv),
# the frontend's npm packages, and the built frontend. Re-runs skip what is already up to date.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

PYTHON=${PYTHON:-$(command -v python3.11 || command -v python3)}
if ! "$PYTHON" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))'; then
  echo "SwarmAtlas needs Python 3.11 (found $("$PYTHON" --version 2>&1)); set PYTHON=..." >&2
  exit 1
fi

if [ ! -x .venv/bin/python ]; then
  echo "==> creating .venv"
  "$PYTHON" -m venv .venv
fi
# extras: "dev" by default; the test command adds "torch" (the CPU build of PyTorch 2.13.0) and
# "dask" (dask + distributed 2026.11.0: the Dask tests start real scheduler and worker processes)
extras=${SWARMATLAS_EXTRAS:-dev}
stamp=.venv/.swarmatlas-installed
want="$extras $(sha256sum pyproject.toml | cut -d' ' -f1)"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  echo "==> installing SwarmAtlas and its Python dependencies ($extras) into .venv"
  # (pip warns about each configured local index that lacks a package; those lines are noise)
  .venv/bin/python -m pip install --quiet --upgrade pip 2>&1 | { grep -v "is ignored: it is neither" || true; }
  .venv/bin/python -m pip install --quiet -e ".[$extras]" 2>&1 | { grep -v "is ignored: it is neither" || true; }
  echo "$want" > "$stamp"
fi

# numba compiles each kernel once into its cache (the paper's, and the general kernel's paths
# for every preset capability model: most of a minute when the cache is cold, ~2 s to check
# when warm; and Guided's density kernel), so the first session under a model does not wait
# for a compiler
echo "==> loading the simulator's compiled kernels (compiled on the first run only)"
.venv/bin/python -c "from swarmatlas.capability import PRESETS; from swarmatlas.workers.tasks import warm_up; warm_up(models=tuple(PRESETS)[1:]); from swarmatlas.learning import guided; guided.warm_up()"

if ! command -v npm >/dev/null 2>&1; then
  echo "npm is needed to build the frontend (apt-get install nodejs npm)" >&2
  exit 1
fi
lock=$(sha256sum package-lock.json | cut -d' ' -f1)
if [ ! -f node_modules/.swarmatlas-lock ] || [ "$(cat node_modules/.swarmatlas-lock)" != "$lock" ]; then
  echo "==> installing frontend packages (npm ci)"
  npm ci --no-audit --no-fund --loglevel=error
  echo "$lock" > node_modules/.swarmatlas-lock
fi
echo "==> building the frontend"
npm run --silent build >/dev/null
