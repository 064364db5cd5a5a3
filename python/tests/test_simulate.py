"""simulate: the numbers of `bbfm sim --json`."""

import json

import pytest

import bbfm
from conftest import RULES, ROOT, run_cli

SCENARIO = ROOT / "scenarios" / "scenario1.toml"


def test_simulate_equals_sim_json():
    result = bbfm.simulate(SCENARIO, bbfm.Controller.load(RULES), runs=3, seed=7)
    out = run_cli("sim", str(SCENARIO), "--controller", str(RULES), "--runs", "3", "--seed", "7", "--json")
    assert out.returncode == 0, out.stderr
    assert result == json.loads(out.stdout)
    assert [r["seed"] for r in result["runs"]] == [7, 8, 9]
    assert result["summary"][0]["runs"] == 3


def test_simulate_takes_a_path_and_several_scenarios():
    two = [SCENARIO, ROOT / "scenarios" / "scenario2.toml"]
    result = bbfm.simulate(two, str(RULES), runs=1, seed=3)
    assert [s["scenario"] for s in result["summary"]] == ["scenario1", "scenario2"]


def test_simulate_bad_inputs(tmp_path):
    c = bbfm.Controller.load(RULES)
    with pytest.raises(ValueError, match="runs"):
        bbfm.simulate(SCENARIO, c, runs=0)
    with pytest.raises(OSError):
        bbfm.simulate(tmp_path / "none.toml", c)
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\nstart = { x = 0 }\n')
    with pytest.raises(bbfm.RuleError) as caught:
        bbfm.simulate(bad, c)
    assert caught.value.errors
    fan = bbfm.Controller.load(ROOT / "tests" / "data" / "fll" / "fan.fll")
    with pytest.raises(ValueError):
        bbfm.simulate(SCENARIO, fan)


def test_runs_frame():
    pandas = pytest.importorskip("pandas", reason="SKIP: pandas is not installed")
    result = bbfm.simulate(SCENARIO, str(RULES), runs=2, seed=1)
    frame = bbfm.runs_frame(result)
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 2
