"""Controller: load, describe, decide, decide_many, trace, membership, export."""

import math

import numpy as np
import pytest

import bbfm
from conftest import RULES, ROOT, run_cli

WALL_AHEAD = dict(d_l=4.0, d_f=0.6, d_r=1.2, alpha=0.5, rho=6.0, e_d=-0.05)


@pytest.fixture(scope="module")
def paper():
    return bbfm.Controller.load(RULES)


def test_load_describes_inputs_outputs_and_behaviours(paper):
    names = [i["name"] for i in paper.inputs]
    assert names == ["d_l", "d_f", "d_r", "alpha", "rho", "e_d"]
    d_f = paper.inputs[1]
    assert d_f["universe"][0] < d_f["universe"][1]
    assert len(d_f["terms"]) >= 2
    assert [o["name"] for o in paper.outputs] == ["u", "omega"]
    assert all(o["points"] > 1 and o["step"] > 0 for o in paper.outputs)
    behaviours = {b["name"]: b for b in paper.behaviours}
    assert sorted(b["priority"] for b in behaviours.values()) == [0, 1, 2]
    assert all(b["rules"] > 0 for b in behaviours.values())
    assert "Controller(" in repr(paper) and paper.path.endswith("bbfm.bbfm")


def test_decide_equals_the_cli(paper):
    decided = paper.decide(**WALL_AHEAD)
    sets = [a for k, v in WALL_AHEAD.items() for a in ("--set", f"{k}={v!r}")]
    out = run_cli("eval", str(RULES), *sets, "--json")
    assert out.returncode == 0, out.stderr
    import json

    assert decided == json.loads(out.stdout)["outputs"]


def test_decide_refuses_missing_unknown_and_nan_inputs(paper):
    with pytest.raises(KeyError, match="no value for e_d"):
        paper.decide(**{k: v for k, v in WALL_AHEAD.items() if k != "e_d"})
    with pytest.raises(KeyError, match="did you mean `d_f`"):
        paper.decide(**WALL_AHEAD, d_ff=1.0)
    with pytest.raises(ValueError, match="NaN"):
        paper.decide(**{**WALL_AHEAD, "d_f": math.nan})
    with pytest.raises(TypeError, match="must be a number"):
        paper.decide(**{**WALL_AHEAD, "d_f": "near"})


def test_out_of_universe_inputs_are_clamped(paper):
    low, high = paper.inputs[1]["universe"]
    far = paper.decide(**{**WALL_AHEAD, "d_f": high + 100.0})
    at_end = paper.decide(**{**WALL_AHEAD, "d_f": high})
    assert far == at_end
    trace = paper.trace(**{**WALL_AHEAD, "d_f": low - 5.0})
    d_f = next(i for i in trace["inputs"] if i["name"] == "d_f")
    assert d_f["clamped"] and d_f["used"] == low
    grid = paper.decide_many({**{k: np.full(2, v) for k, v in WALL_AHEAD.items()},
                              "d_f": np.array([high, high + 100.0])})
    assert grid["u"][0] == grid["u"][1] and grid["omega"][0] == grid["omega"][1]


def test_decide_many_matches_decide_for_both_forms(paper):
    rng = np.random.default_rng(5)
    rows = 200
    data = {
        "d_l": rng.uniform(0.1, 4.5, rows),
        "d_f": rng.uniform(0.1, 4.5, rows),
        "d_r": rng.uniform(0.1, 4.5, rows),
        "alpha": rng.uniform(-3.3, 3.3, rows),
        "rho": rng.uniform(0, 20, rows),
        "e_d": rng.uniform(-0.3, 0.3, rows),
    }
    many = paper.decide_many(data)
    assert set(many) == {"u", "omega"}
    assert many["u"].dtype == np.float64 and many["u"].shape == (rows,)
    one = bbfm.Controller.load(RULES)
    for r in range(0, rows, 17):
        decided = one.decide(**{k: float(v[r]) for k, v in data.items()})
        assert decided["u"] == many["u"][r] and decided["omega"] == many["omega"][r]
    # A 2-D table in another column order, with ints and a non-contiguous view.
    order = ["rho", "alpha", "e_d", "d_r", "d_f", "d_l"]
    table = np.column_stack([data[k] for k in order])
    assert np.array_equal(paper.decide_many(table, columns=order)["u"], many["u"])
    assert np.array_equal(
        paper.decide_many({k: v[::2] for k, v in data.items()})["omega"], many["omega"][::2]
    )
    ints = paper.decide_many({k: np.ones(3, dtype=np.int64) for k in data})
    assert ints["u"].shape == (3,)
    empty = paper.decide_many({k: np.array([]) for k in data})
    assert empty["u"].shape == (0,)


def test_decide_many_reports_nan_rows_as_the_cli_refuses_them(paper):
    data = {k: np.full(4, v) for k, v in WALL_AHEAD.items()}
    data["d_f"][1] = np.nan
    data["rho"][3] = np.nan
    with pytest.raises(bbfm.InputError) as caught:
        paper.decide_many(data)
    assert caught.value.cells == [(1, "d_f"), (3, "rho")]
    assert "row 1 `d_f`" in str(caught.value)
    propagated = paper.decide_many(data, nan="propagate")
    assert np.isnan(propagated["u"][[1, 3]]).all()
    assert not np.isnan(propagated["u"][[0, 2]]).any()
    with pytest.raises(ValueError, match="nan must be"):
        paper.decide_many(data, nan="skip")


def test_decide_many_bad_shapes_and_names(paper):
    good = {k: np.zeros(3) for k, _ in WALL_AHEAD.items()}
    with pytest.raises(KeyError, match="no column for input `e_d`"):
        paper.decide_many({k: v for k, v in good.items() if k != "e_d"})
    with pytest.raises(ValueError, match="has 2 values"):
        paper.decide_many({**good, "rho": np.zeros(2)})
    with pytest.raises(ValueError, match="one-dimensional"):
        paper.decide_many({**good, "rho": np.zeros((3, 1))})
    with pytest.raises(TypeError, match="columns="):
        paper.decide_many(np.zeros((3, 6)))
    with pytest.raises(ValueError, match="shape"):
        paper.decide_many(np.zeros((3, 5)), columns=list(good))
    with pytest.raises(KeyError, match="not an input"):
        paper.decide_many(np.zeros((3, 6)), columns=[*list(good)[:5], "speed"])
    with pytest.raises(ValueError, match="two columns"):
        paper.decide_many(np.zeros((3, 7)), columns=[*good, "d_l"])


def test_decide_many_equals_eval_csv_bit_for_bit_on_100000_rows(paper, tmp_path):
    rng = np.random.default_rng(16)
    rows = 100_000
    names = [i["name"] for i in paper.inputs]
    table = np.column_stack([
        rng.uniform(-0.5, 5.0, rows), rng.uniform(-0.5, 5.0, rows), rng.uniform(-0.5, 5.0, rows),
        rng.uniform(-3.5, 3.5, rows), rng.uniform(0, 25, rows), rng.uniform(-0.4, 0.4, rows),
    ])
    path = tmp_path / "rows.csv"
    with open(path, "w") as f:
        f.write(",".join(names) + "\n")
        for row in table:
            f.write(",".join(repr(float(v)) for v in row) + "\n")
    out = run_cli("eval", str(RULES), "--csv", str(path))
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0] == ",".join(names + ["u", "omega"])
    cli = np.array([[float(x) for x in line.split(",")] for line in lines[1:]])
    assert cli.shape == (rows, 8)
    many = paper.decide_many(table, columns=names)
    assert np.array_equal(cli[:, :6].view(np.uint64), table.view(np.uint64))
    assert np.array_equal(cli[:, 6].view(np.uint64), many["u"].view(np.uint64))
    assert np.array_equal(cli[:, 7].view(np.uint64), many["omega"].view(np.uint64))


def test_trace_is_plain_data(paper):
    trace = paper.trace(**WALL_AHEAD)
    assert {o["name"]: o["value"] for o in trace["outputs"]} == paper.decide(**WALL_AHEAD)
    assert len(trace["behaviours"]) == 3
    assert all(isinstance(r["strength"], float) for b in trace["behaviours"] for r in b["rules"])


def test_membership_of_input_and_output_terms(paper):
    d_f = paper.inputs[1]
    xs = np.linspace(*d_f["universe"], 11)
    degrees = paper.membership("d_f", d_f["terms"][0], xs)
    assert degrees.shape == (11,) and ((0 <= degrees) & (degrees <= 1)).all()
    assert degrees.max() > 0.5
    grid = paper.membership("d_f", d_f["terms"][0], xs.reshape(11, 1))
    assert grid.shape == (11, 1)
    u = paper.outputs[0]
    assert paper.membership("u", u["terms"][-1], [u["universe"][1]]).shape == (1,)
    with pytest.raises(KeyError, match="not a term of `d_f`"):
        paper.membership("d_f", "Huge", xs)
    with pytest.raises(KeyError, match="not a variable"):
        paper.membership("speed", "N", xs)


def test_export_fll_fcl_and_c(paper, tmp_path):
    fan = bbfm.Controller.load(ROOT / "tests" / "data" / "fll" / "fan.fll")
    fll = fan.export("fll")
    assert "Engine:" in fll
    written = tmp_path / "fan.fll"
    written.write_text(fll)
    again = bbfm.Controller.load(written)
    situation = dict(temperature=31.0, humidity=55.0)
    assert again.decide(**situation) == fan.decide(**situation)
    with pytest.raises(ValueError, match="FCL has no hedges"):
        fan.export("fcl")
    fcl = sorted((ROOT / "tests" / "data" / "fcl" / "ok").glob("*.fcl"))[0]
    assert "FUNCTION_BLOCK" in bbfm.Controller.load(fcl).export("fcl")
    out = run_cli("export", str(ROOT / "tests" / "data" / "fll" / "fan.fll"), "--to", "fll")
    assert out.stdout == fll
    # The paper's lexicographic fusion has no FLL: the refusal names it.
    with pytest.raises(ValueError, match="lexicographic fusion"):
        paper.export("fll")
    header = paper.export("c", prefix="nav")
    assert "nav_decide" in header
    out = run_cli("export", str(RULES), "--to", "c", "--prefix", "nav")
    assert out.stdout == header
    with pytest.raises(ValueError, match="not an export format"):
        paper.export("json")
    with pytest.raises(ValueError, match="prefix|identifier"):
        paper.export("c", prefix="not a name")


def test_load_fusion_profile_and_params(tmp_path):
    plus = bbfm.Controller.load(ROOT / "rules" / "bbfm-plus.bbfm")
    with pytest.raises(ValueError, match="fusion"):
        bbfm.Controller.load(RULES, fusion="no-such-fusion")
    with pytest.raises(ValueError, match="not a profile"):
        bbfm.Controller.load(RULES, profile="octave")
    with pytest.raises(ValueError, match="imported engine"):
        bbfm.Controller.load(RULES, profile="fuzzylite")
    fan = bbfm.Controller.load(ROOT / "tests" / "data" / "fll" / "fan.fll", profile="pyfuzzylite")
    assert [o["name"] for o in fan.outputs]
    tuned = bbfm.Controller.load(ROOT / "rules" / "bbfm-plus.bbfm", params={"clear_stop": 0.12})
    assert len(tuned.inputs) == len(plus.inputs)
    with pytest.raises(KeyError, match="not a parameter"):
        bbfm.Controller.load(RULES, params={"clear_stop": 0.1})


def test_other_formats_load():
    for path in sorted((ROOT / "tests" / "data").glob("f*/*.f[icl][sl]")):
        try:
            c = bbfm.Controller.load(path)
        except bbfm.RuleError:
            continue  # fixtures of errors
        assert c.outputs, path
