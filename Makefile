# Two entry points, each installs what it needs (apt packages for EGL, .venv, the package) when missing.
export MUJOCO_GL ?= egl
export HF_HUB_OFFLINE ?= 1
PY := .venv/bin/python

.PHONY: setup demo test lint mutation lock

setup:
	bash scripts/setup_env.sh

demo: setup
	$(PY) -m apps.demo --out outputs/demo

test: setup lint
	$(PY) -m pytest -q tests

# Renew constraints.txt (every dependency at its newest allowed version); then rm -rf .venv && make test.
lock:
	bash scripts/update_constraints.sh

lint: setup
	.venv/bin/ruff check .

# Mutation testing of the maths (slow, not part of CI). Kill rate per file in
# tests/mutation/results.json; survivors must be listed in tests/mutation/equivalent_mutants.toml.
mutation: setup
	PYTHONPATH= $(PY) scripts/mutation_report.py --max-children $$(nproc)
