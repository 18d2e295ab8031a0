#!/usr/bin/env bash
# Create (or reuse) dfx's virtual environment and install dfx into it.
#
# The environment is ~6 GB (LeRobot pins torch < 2.12, so pip takes a CUDA build), so it lives
# outside the checkout, keyed by a hash of pyproject.toml and requirements.lock: a fresh clone with the
# same dependencies reuses it, a changed dependency list builds a new one. `.venv` links to it.
# requirements.lock pins every package to the versions the recorded results ran with (`make lock`
# writes it from .venv), so a fresh install months later resolves the same ones; without it pip
# resolves pyproject.toml's ranges afresh.
set -euo pipefail
cd "$(dirname "$0")/.."

find_python312() {
  local candidates=(python3.12 "$HOME"/.pyenv/versions/3.12.*/bin/python3.12 /usr/local/bin/python3.12 /usr/bin/python3.12)
  for p in "${candidates[@]}"; do
    if command -v "$p" >/dev/null 2>&1 && "$p" -c 'import sys; assert sys.version_info[:2] == (3, 12)' 2>/dev/null; then
      command -v "$p"; return 0
    fi
  done
  return 1
}

PY=${PYTHON312:-$(find_python312)} || {
  echo "dfx needs Python 3.12 (LeRobot 0.6 requires >= 3.12). Tried python3.12 on PATH and" >&2
  echo "~/.pyenv/versions/3.12.*/bin/python3.12. Install it (e.g. 'pyenv install 3.12') or set PYTHON312=/path/to/python3.12." >&2
  exit 1
}

LOCK=requirements.lock
HASH=$(cat pyproject.toml $( [ -f $LOCK ] && echo $LOCK ) | sha1sum | cut -c1-12)
CACHE=${DFX_VENV_CACHE:-$HOME/.cache/dfx/venvs}
VENV="$CACHE/py312-$HASH"

mkdir -p "$CACHE"
# One install at a time into a shared environment (two clones running `make install` at once would race pip).
exec 9>"$CACHE/.py312-$HASH.lock"
flock 9

if [ ! -f "$VENV/.dfx-complete" ]; then
  echo "creating $VENV with $PY (first time: ~3 minutes, ~6 GB)"
  rm -rf "$VENV"
  "$PY" -m venv "$VENV"
  "$VENV/bin/python" -m pip install --quiet --upgrade pip
  "$VENV/bin/python" -m pip install --quiet $( [ -f $LOCK ] && echo "-c $LOCK" ) -e '.[dev]'
  touch "$VENV/.dfx-complete"   # written last: an interrupted install is redone
fi
ln -sfn "$VENV" .venv
CHECKOUT=$(pwd -P)
# Whether the environment's `import <module>` loads it from <folder>, asked from outside the checkout: inside
# it, the working directory would shadow the install and the check would always pass.
imports_from() {
  (cd / && "$VENV/bin/python" -c 'import importlib, pathlib, sys; m = importlib.import_module(sys.argv[1]); sys.exit(pathlib.Path(m.__file__).resolve().parents[1] != pathlib.Path(sys.argv[2]).resolve())' "$1" "$2") 2>/dev/null
}
# Point the (shared) environment's editable install at this checkout.
if ! imports_from dfx "$CHECKOUT"; then
  .venv/bin/python -m pip install --quiet --no-deps --no-build-isolation -e .
fi
# LeRobot finds dfx's policy plugin by its distribution name (lerobot_policy_*): install it from this checkout.
if ! imports_from lerobot_policy_dfx "$CHECKOUT/plugins/lerobot_policy_dfx"; then
  .venv/bin/python -m pip install --quiet --no-deps --no-build-isolation -e plugins/lerobot_policy_dfx
fi
imports_from dfx "$CHECKOUT" || { echo "the environment's dfx still loads from elsewhere than $CHECKOUT" >&2; exit 1; }
echo "dfx environment ready: .venv -> $VENV"
