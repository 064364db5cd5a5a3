#!/usr/bin/env bash
# README's test command: `cargo test`, then each extra suite, each in its own section.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "=== cargo test"
cargo test

echo "=== python: the ROS bridge's plain-Python part (ros/test_bridge.py)"
python3 -m unittest discover -s ros -p 'test_*.py'
