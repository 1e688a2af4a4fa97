# Two entry points, each installs what it needs (apt packages for EGL, .venv, the package) when missing.
export MUJOCO_GL ?= egl
export HF_HUB_OFFLINE ?= 1
PY := .venv/bin/python

.PHONY: setup demo test

setup:
	bash scripts/setup_env.sh

demo: setup
	$(PY) -m apps.demo --out outputs/demo

test: setup
	$(PY) -m pytest -q tests
