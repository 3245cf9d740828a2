#!/usr/bin/env bash
# Quickstart 2: set up (first run only) and run every test: lint, type checks, the Python suite
# (unit, slow, real server, Dask scheduler and worker processes, end-to-end in Chromium), a JIT-off
# run of the kernels, the frontend unit tests and the documentation site, built in strict mode.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
SWARMATLAS_EXTRAS=dev,torch,dask,video,notebook,swarmsim,docs bash scripts/setup.sh

if ! command -v chromium >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "==> installing Debian's chromium for the end-to-end tests"
    apt-get update -qq >/dev/null
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  else
    echo "chromium is needed for the end-to-end tests: apt-get install chromium" >&2
    exit 1
  fi
fi

export PATH="$PWD/.venv/bin:$PATH"
echo "==> ruff"
ruff check backend tests benchmarks
echo "==> mypy"
mypy
echo "==> frontend unit tests (vitest)"
npm test --silent
echo "==> kernels with the JIT off (NUMBA_DISABLE_JIT=1), with their line coverage"
NUMBA_DISABLE_JIT=1 coverage run --data-file=.coverage.nojit --source=swarmatlas.sim \
  -m pytest -q -p no:cacheprovider tests/sim/test_simulate.py -k "naive or by_hand or sensor or walls"
coverage report --data-file=.coverage.nojit --include="*/sim/kernels.py"
NUMBA_DISABLE_JIT=1 python -m pytest -q -p no:cacheprovider -W "ignore:overflow encountered" \
  tests/sim/test_general.py -k "by_hand or bad_input"
echo "==> documentation site (mkdocs build --strict: a broken link, anchor or reference fails it)"
NO_MKDOCS_2_WARNING=1 mkdocs build --strict --site-dir site 2>&1 | { grep -v "^INFO" || true; }
echo "==> Python test suite"
python -m pytest -q "$@"
