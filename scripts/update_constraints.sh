#!/usr/bin/env bash
# Re-resolves every dependency to its newest allowed version and writes them to constraints.txt, the lock that
# scripts/setup_env.sh (and so `make test` and CI) installs from. Run it deliberately (`make lock`), then
# `rm -rf .venv && make test`, and commit constraints.txt with the README's "Tested versions" line if green.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3.12}
command -v "$PYTHON" >/dev/null || PYTHON=python
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$PYTHON" -m venv "$work/venv"
"$work/venv/bin/pip" install -q --upgrade pip
echo "[lock] resolving pip install -e .[dev] without constraints"
"$work/venv/bin/pip" install -q -e ".[dev]"
{
  echo "# The versions CI installs (pip install -c constraints.txt). Regenerate with: make lock"
  echo "# Resolved $(date -u +%Y-%m-%d) with $("$work/venv/bin/python" --version) on $(uname -m)."
  "$work/venv/bin/pip" freeze --all --exclude-editable
} > constraints.txt.tmp
mv constraints.txt.tmp constraints.txt
echo "[lock] wrote constraints.txt ($(grep -vc '^#' constraints.txt) packages)"
