#!/usr/bin/env bash
# The README's test command: set up .venv, lint, type-check, run the default test tiers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh test,ray   # Ray too: the batch tests compare the Ray backend with the local one
.venv/bin/ruff check cosim agents analysis tests benchmarks
.venv/bin/mypy
set +e
.venv/bin/python -m pytest "$@"
rc=$?
set -e
if [ "$rc" -eq 5 ]; then
  echo "pytest collected no tests: failing" >&2
  exit 1
fi
exit "$rc"
