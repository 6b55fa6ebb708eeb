#!/usr/bin/env bash
# Refresh requirements-lock.txt from pyproject.toml: every dependency of the project, of every extra and of
# every dependency group (the build tools, uv itself), in one universal resolution by uv (Linux, macOS and
# Windows; Python 3.11 and later), within the ranges of pyproject.toml and scripts/lock-constraints.txt.
# Pins already in the lock are kept unless a range excludes them. Extra arguments go to `uv pip compile`:
#   bash scripts/lock.sh                         # after adding or changing a requirement
#   bash scripts/lock.sh --upgrade-package NAME  # bump one package
#   bash scripts/lock.sh --upgrade               # bump everything
# Then install from it: bash scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/uv ]; then
  [ -x .venv/bin/python ] || { echo "lock.sh: no .venv: run bash scripts/setup.sh first" >&2; exit 1; }
  .venv/bin/python -m pip install -q -c requirements-lock.txt uv  # the uv pinned in the lock
fi
.venv/bin/uv pip compile pyproject.toml --all-extras --group build --group lock --universal --python-version 3.11 \
  -c scripts/lock-constraints.txt --custom-compile-command "bash scripts/lock.sh" -o requirements-lock.txt "$@" \
  >/dev/null
.venv/bin/python scripts/check_lock.py
