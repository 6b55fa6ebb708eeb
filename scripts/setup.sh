#!/usr/bin/env bash
# Create .venv at the repo root and install the project. torch 2.13.0 first (the CPU build on this disk),
# so the project's torch range installs nothing more. Usage: setup.sh [EXTRAS] (default: test).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3.11}
command -v "$PY" >/dev/null 2>&1 || PY=python3
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q "torch==2.13.0"
.venv/bin/python -m pip install -q -e ".[${1:-test}]"
