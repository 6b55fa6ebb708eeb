#!/usr/bin/env bash
# pytest in .venv; "no tests collected" (exit 5) is a failure, not a pass.
set -uo pipefail
cd "$(dirname "$0")/.."
# a crash (also at interpreter exit, after pytest's own handler is gone) prints every thread's Python stack
export PYTHONFAULTHANDLER=1
.venv/bin/python -m pytest "$@"
rc=$?
if [ "$rc" -eq 5 ]; then
  echo "pytest collected no tests: failing" >&2
  exit 1
fi
exit "$rc"
