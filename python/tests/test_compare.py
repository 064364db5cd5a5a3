"""The side-by-side benchmark script runs and its libraries decide alike."""

import sys

import pytest

from conftest import ROOT

for name in ("fuzzylite", "skfuzzy", "simpful"):
    pytest.importorskip(name, reason=f"SKIP: {name} is not installed (pip install pyfuzzylite scikit-fuzzy simpful)")

sys.path.insert(0, str(ROOT / "python" / "bench"))
import compare  # noqa: E402


def test_the_fll_engine_reads_in_pyfuzzylite_and_bbfm(tmp_path):
    blocks = compare.rule_tables()
    assert len(blocks["obstacle_avoidance"]) == 26 and len(blocks["goal_reaching"]) == 15
    fll = compare.fll_text(blocks)
    path = tmp_path / "oa_gr.fll"
    path.write_text(fll)
    import bbfm

    ours = bbfm.Controller.load(path, profile="pyfuzzylite")
    data = compare.situations(50)
    theirs = compare.pyfuzzylite_decider(fll, data)
    many = ours.decide_many({k: v for k, v in data.items() if k != "e_d"})
    for r in range(50):
        u, omega = theirs(r)
        assert abs(u - many["u"][r]) < 1e-6 and abs(omega - many["omega"][r]) < 1e-6, r


def test_every_library_gives_a_figure(capsys):
    assert compare.main(["compare.py", "--rows", "2000", "--budget", "0.2", "--json"]) == 0
    import json

    figures = json.loads(capsys.readouterr().out)
    assert len(figures) == 7 and all(v > 0 for v in figures.values())
