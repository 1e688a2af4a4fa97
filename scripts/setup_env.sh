#!/usr/bin/env bash
# Creates .venv (Python 3.12) with the package installed editable, and the apt packages for offscreen MuJoCo (EGL).
# Every Python package is installed at the version in constraints.txt (the lock; `make lock` renews it).
# Idempotent: each step is skipped when already done.
set -euo pipefail
cd "$(dirname "$0")/.."

APT_PACKAGES=(libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 libgl1 libopengl0)
missing=()
for p in "${APT_PACKAGES[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "[setup] apt-get install ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi

PYTHON=${PYTHON:-python3.12}
command -v "$PYTHON" >/dev/null || PYTHON=python
if [ ! -x .venv/bin/python ]; then
  echo "[setup] creating .venv with $($PYTHON --version)"
  "$PYTHON" -m venv .venv
  .venv/bin/pip install -q -c constraints.txt pip
fi
if [ ! -f .venv/.installed ] || [ pyproject.toml -nt .venv/.installed ] || [ constraints.txt -nt .venv/.installed ]; then
  echo "[setup] pip install -c constraints.txt -e .[dev] (torch and lerobot: a few minutes the first time)"
  .venv/bin/pip install -q -c constraints.txt -e ".[dev]"
  touch .venv/.installed
fi
.venv/bin/python -c "import lerobot_policy_videoglue" 
