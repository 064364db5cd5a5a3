"""The Ray example: a sweep on a local Ray instance equals the same sweep on one machine."""

import pytest

from conftest import ROOT

ray = pytest.importorskip("ray", reason="SKIP: ray is not installed (pip install ray)")

import sys  # noqa: E402

sys.path.insert(0, str(ROOT / "python" / "examples"))
import ray_sweep  # noqa: E402


@pytest.fixture(scope="module")
def local_ray():
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def test_sweep_on_ray_equals_the_single_machine_sweep(local_ray):
    worlds = ray_sweep.WORLDS[:2]
    sets = ray_sweep.PARAMETER_SETS[:2]
    on_ray = ray_sweep.sweep_ray(worlds, sets, runs=2, seed=5, root=str(ROOT))
    alone = ray_sweep.sweep_local(worlds, sets, runs=2, seed=5)
    assert len(on_ray) == 4
    assert on_ray == alone
    # The parameter sets change the controller: not every pair's runs are alike.
    assert len({repr(r["runs"]) for _, _, r in alone}) > 1
