#!/usr/bin/env bash
# README's test command: `cargo test`, then each extra suite, each in its own section.
# A suite that cannot run here says SKIP; with BBFM_REQUIRE_PYTHON=1 (CI) the
# Python package's fails instead.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "=== cargo test"
cargo test

echo "=== python: the ROS bridge's plain-Python part (ros/test_bridge.py)"
python3 -m unittest discover -s ros -p 'test_*.py'

echo "=== python: the bbfm package (python/)"
python_skip() {
  if [ "${BBFM_REQUIRE_PYTHON:-}" = 1 ]; then
    echo "error: the Python tests cannot run: $1" >&2
    exit 1
  fi
  echo "SKIP: the Python tests: $1"
}
if ! command -v python3 >/dev/null; then
  python_skip "no python3"
elif ! python3 -c "import numpy, pytest" 2>/dev/null; then
  python_skip "numpy and pytest are needed (pip install numpy pytest)"
else
  # A virtual environment of our own that sees the installed packages (numpy,
  # pytest, ray, the fuzzy libraries); the wheel is built and installed into it.
  venv=target/python-venv
  [ -x "$venv/bin/python" ] || python3 -m venv --system-site-packages "$venv"
  "$venv/bin/python" -m pip install --quiet --force-reinstall --no-deps ./python
  BBFM_BIN="$PWD/target/debug/bbfm" "$venv/bin/python" -m pytest -rs python/tests
fi
