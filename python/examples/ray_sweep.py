"""A sweep of `bbfm.simulate` over worlds x parameter sets, on Ray.

Each (world, parameter set) pair is one Ray task: it loads the extended controller
(`rules/bbfm-plus.bbfm`) with the set's `param` values and simulates the world's runs.
A run's result depends only on its world, controller and seed, so the sweep gives
exactly the numbers of the same calls on one machine (`sweep_local`), which the test
(`python/tests/test_ray_sweep.py`) checks on a local Ray instance.

    python python/examples/ray_sweep.py                       # local Ray, every core
    RAY_ADDRESS=ray://head:10001 python python/examples/ray_sweep.py   # a cluster

On a cluster every node needs the bbfm package (`pip install ./python` from a clone)
and the rule and scenario files: the script ships the repository as Ray's working
directory (`runtime_env={"working_dir": ROOT}`) and names the files relative to it.
"""

from __future__ import annotations

import itertools
import json
import os
import sys
from pathlib import Path
from typing import Dict, List, Sequence, Tuple

import bbfm

ROOT = Path(__file__).resolve().parents[2]
RULES = "rules/bbfm-plus.bbfm"
WORLDS = ["scenarios/scenario1.toml", "scenarios/scenario2.toml", "scenarios/office1.toml"]
# The clearance thresholds of obstacle handling, as `bbfm tune` would vary them.
PARAMETER_SETS: List[Dict[str, float]] = [
    {},
    {"clear_stop": 0.06, "clear_near": 0.17},
    {"clear_stop": 0.12, "clear_near": 0.25},
]


def simulate_one(root: str, world: str, params: Dict[str, float], runs: int, seed: int) -> dict:
    """One world with one parameter set: `bbfm.simulate`'s result."""
    controller = bbfm.Controller.load(os.path.join(root, RULES), params=params)
    return bbfm.simulate(os.path.join(root, world), controller, runs=runs, seed=seed)


def pairs(worlds: Sequence[str], parameter_sets: Sequence[Dict[str, float]]):
    return list(itertools.product(worlds, parameter_sets))


def sweep_local(
    worlds: Sequence[str], parameter_sets: Sequence[Dict[str, float]], runs: int, seed: int,
    root: str = str(ROOT),
) -> List[Tuple[str, Dict[str, float], dict]]:
    """The sweep on this machine, one pair after the other."""
    return [(w, p, simulate_one(root, w, p, runs, seed)) for w, p in pairs(worlds, parameter_sets)]


def sweep_ray(
    worlds: Sequence[str], parameter_sets: Sequence[Dict[str, float]], runs: int, seed: int,
    root: str = ".",
) -> List[Tuple[str, Dict[str, float], dict]]:
    """The sweep as Ray tasks, one per pair, in the order of `sweep_local`.

    `root` is where the tasks find the files: "." is Ray's working directory (the
    repository shipped by `ray.init(runtime_env={"working_dir": ...})`).
    """
    import ray
    import ray.cloudpickle

    # The tasks' code travels with them: the workers need bbfm, not this file.
    ray.cloudpickle.register_pickle_by_value(sys.modules[simulate_one.__module__])
    # One thread per task: Ray spreads the tasks over the cores.
    task = ray.remote(num_cpus=1)(simulate_one).options(
        runtime_env={"env_vars": {"RAYON_NUM_THREADS": "1"}}
    )
    todo = pairs(worlds, parameter_sets)
    results = ray.get([task.remote(root, w, p, runs, seed) for w, p in todo])
    return [(w, p, r) for (w, p), r in zip(todo, results)]


def main(argv: Sequence[str]) -> int:
    import ray

    runs = int(argv[1]) if len(argv) > 1 else 15
    ray.init(
        address=os.environ.get("RAY_ADDRESS"),
        runtime_env={"working_dir": str(ROOT), "excludes": ["target/", ".git/", "report/"]},
    )
    for world, params, result in sweep_ray(WORLDS, PARAMETER_SETS, runs, seed=1):
        summary = result["summary"][0]
        print(json.dumps({"world": world, "params": params,
                          "success_rate": summary["success_rate"], "runs": summary["runs"]}))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
