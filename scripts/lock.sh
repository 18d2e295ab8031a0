#!/usr/bin/env bash
# Pin dfx's environment: write every package .venv holds (but dfx and its plugin) to requirements.lock,
# which scripts/install.sh passes to pip as constraints. To move to newer versions within
# pyproject.toml's ranges: delete requirements.lock, `make install` (a fresh resolve), `make lock`.
set -euo pipefail
cd "$(dirname "$0")/.."
{
  echo "# Every package's version, as the recorded results ran with; written by \`make lock\` (scripts/lock.sh)."
  .venv/bin/python -m pip freeze --exclude-editable | grep -viE '^(dfx|lerobot[-_]policy[-_]dfx)(==| @)'
} > requirements.lock
echo "requirements.lock: $(grep -vc '^#' requirements.lock) packages pinned"
