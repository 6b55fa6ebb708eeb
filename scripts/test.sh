#!/usr/bin/env bash
# The README's test command: set up .venv (with Ray, for the backend comparison), lint, type-check, and run
# the default test tiers (everything but -m slow). Extra arguments go to pytest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test,ray
.venv/bin/ruff check cosim agents analysis tests benchmarks scripts examples
.venv/bin/mypy
bash scripts/pytest.sh "$@"
