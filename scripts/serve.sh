#!/usr/bin/env bash
# Quickstart 1: set up (first run only) and start SwarmAtlas on http://127.0.0.1:8000.
# Extra arguments go to `swarmatlas serve` (e.g. --port 8080 --data-dir ./data --workers 2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
exec .venv/bin/swarmatlas serve "$@"
