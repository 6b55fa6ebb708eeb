#!/usr/bin/env bash
# Create .venv at the repo root and install the project into it from the lock (requirements-lock.txt), so
# every machine gets the versions CI tested. Prints each step and the time it took.
# Usage: setup.sh [EXTRAS] (default: test; e.g. test,ray).
#   PYTHON           the interpreter for a new venv (default python3.11, else python3; 3.11 or later)
#   TORCH_INDEX_URL  an index with torch's CPU build, tried when pip's own indexes have none
#                    (default https://download.pytorch.org/whl/cpu)
set -euo pipefail
cd "$(dirname "$0")/.."
lock=requirements-lock.txt
extras=${1:-test}
venv=$(pwd)/.venv
py=$venv/bin/python
start=$SECONDS
last=$SECONDS
step() { printf 'setup: %s\n' "$*"; last=$SECONDS; }
done_() { printf 'setup:   done in %d s\n' "$((SECONDS - last))"; }
pip_install() { "$py" -m pip install -q -c "$lock" "$@"; }

if [ ! -x "$py" ]; then
  PY=${PYTHON:-python3.11}
  command -v "$PY" >/dev/null 2>&1 || PY=python3
  if ! "$PY" -c 'import sys; sys.exit(sys.version_info < (3, 11))' 2>/dev/null; then
    echo "setup: $PY is $("$PY" --version 2>&1); the project needs Python 3.11 or later: set PYTHON" >&2
    exit 1
  fi
  step "creating the venv $venv with $("$PY" --version 2>&1)"
  "$PY" -m venv "$venv"
  done_
else
  echo "setup: using the venv $venv ($("$py" --version 2>&1))"
fi

step "pip, setuptools and wheel at the lock's versions"
pip_install pip setuptools wheel
done_

# torch: the CPU build (about 0.8 GB) where one is reachable; PyPI's Linux wheels are the CUDA build (about
# 4 GB with its CUDA libraries), which the project does not need (it trains on the CPU).
torch_pin=$(grep -E '^torch==' "$lock" | sed 's/ .*//')
have=$("$py" -c 'import importlib.metadata as m; print(m.version("torch"))' 2>/dev/null || true)
if [ -n "$have" ] && [ "${have%%+*}" = "${torch_pin#torch==}" ]; then
  echo "setup: $torch_pin is installed ($have)"
else
  step "$torch_pin: looking for its CPU build"
  report=$(mktemp)
  "$py" -m pip install -q --dry-run --ignore-installed --no-deps --report "$report" -c "$lock" "$torch_pin"
  picked=$("$py" -c 'import json, sys; print(json.load(open(sys.argv[1]))["install"][0]["metadata"]["version"])' \
           "$report")
  rm -f "$report"
  index=${TORCH_INDEX_URL:-https://download.pytorch.org/whl/cpu}
  if [[ $picked == *+cpu ]] || [ "$(uname -s)" != Linux ]; then
    echo "setup:   pip's indexes give torch $picked"
    pip_install "$torch_pin"
  elif "$py" -c 'import sys, urllib.request; urllib.request.urlopen(sys.argv[1], timeout=10)' "$index/torch/" \
       >/dev/null 2>&1; then
    echo "setup:   from $index"
    pip_install --index-url "$index" --extra-index-url https://pypi.org/simple "$torch_pin"
  else
    echo "setup:   no CPU build is reachable (pip's indexes give torch $picked; $index does not answer):"
    echo "setup:   installing PyPI's, the CUDA build with its CUDA libraries (about 4 GB). To avoid it, set"
    echo "setup:   TORCH_INDEX_URL to an index with the CPU build, or install torch's CPU build first."
    pip_install "$torch_pin"
  fi
  done_
fi
"$py" -W ignore -c 'import torch; c = torch.version.cuda
print(f"setup: torch {torch.__version__}, " + (f"the CUDA {c} build" if c else "the CPU build"))'

step "the project (editable) with [$extras]"
pip_install --no-build-isolation -e ".[$extras]"
done_

step "checking the venv against the lock"
"$py" -m pip check
"$py" scripts/check_lock.py --installed
done_
echo "setup: ready in $((SECONDS - start)) s: $venv ($(du -sh "$venv" 2>/dev/null | cut -f1)); run .venv/bin/cosim --help"
