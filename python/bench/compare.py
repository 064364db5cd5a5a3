"""Side by side: the paper's obstacle avoidance and goal reaching in pyfuzzylite,
scikit-fuzzy (low-level API) and simpful, against bbfm's `decide` and `decide_many`.

    python python/bench/compare.py [--rows N] [--json]

The rule base is the two behaviours of `rules/bbfm.bbfm` (Tables 1-3 of the paper):
their terms (written out below with the file's parameter values) and rule tables (read
from the file). For the Python libraries it is one Mamdani engine of two rule blocks,
written as FLL by this script: min for `and`, min implication, max aggregation over both
blocks, the output sets on bbfm's grids (u: 131 points, omega: 861) and a centroid,
since those libraries defuzzify. bbfm is timed twice: on that same FLL engine
(`Controller.load(fll)`, fuzzylite's semantics) and on `rules/bbfm.bbfm` itself (three
behaviours and the lexicographic fusion, more work per decision). Every library decides
the same seeded situations; the decisions on the FLL engine are checked to agree between
pyfuzzylite and bbfm. Prints a Markdown table of microseconds per decision and the
ratios to `decide_many`.
"""

from __future__ import annotations

import argparse
import json
import math
import re
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import bbfm

ROOT = Path(__file__).resolve().parents[2]
RULES = ROOT / "rules" / "bbfm.bbfm"
INPUTS = ["d_l", "d_f", "d_r", "alpha", "rho", "e_d"]

# (name, low, high, [(term, kind, a, b)]): sigmoid(a = slope, b = centre), gaussian(a = mean, b = sigma),
# rules/bbfm.bbfm's shapes with its `param` values.
DISTANCE = [("N", "sigmoid", -10, 0.7), ("M", "gaussian", 1.05, 0.3), ("F", "sigmoid", 10, 1.4)]
VARIABLES_IN = [
    ("d_l", 0, 4, DISTANCE),
    ("d_f", 0, 4, DISTANCE),
    ("d_r", 0, 4, DISTANCE),
    ("alpha", -math.pi, math.pi, [("LN", "sigmoid", -6, -1.45), ("N", "gaussian", -0.8, 0.71),
                                  ("Z", "gaussian", 0, 0.08), ("P", "gaussian", 0.8, 0.71),
                                  ("LP", "sigmoid", 6, 1.45)]),
    ("rho", 0, 20, [("N", "gaussian", 0, 0.3), ("M", "gaussian", 1.0, 0.55), ("F", "sigmoid", 6, 1.65)]),
]
VARIABLES_OUT = [
    ("u", 0, 1.3, 131, [("S", "gaussian", 0, 0.15), ("M", "gaussian", 0.3, 0.1), ("L", "gaussian", 1.3, 0.3)]),
    ("omega", -4.3, 4.3, 861, [("LNo", "gaussian", -3.0, 0.5), ("No", "gaussian", -1.5, 0.5),
                               ("Zo", "gaussian", 0, 0.05), ("Po", "gaussian", 1.5, 0.5),
                               ("LPo", "gaussian", 3.0, 0.5)]),
]


def rule_tables():
    """The two behaviours' rows from rules/bbfm.bbfm: [(condition {var: term}, (u, omega))]."""
    text = RULES.read_text()
    blocks = {}
    for name in ("obstacle_avoidance", "goal_reaching"):
        body = text[text.index(f"behaviour {name}"):]
        header = re.search(r"table \(([^)]*)\) => \(([^)]*)\) \{", body)
        columns = [c.strip() for c in header.group(1).split(",")]
        rows = []
        for line in body[header.end():body.index("}", header.end())].splitlines():
            line = line.split("#")[0].strip()
            if "=>" not in line:
                continue
            cells, conclusion = line.split(":", 1)[1].split("=>")
            condition = {v: t for v, t in zip(columns, cells.split()) if t != "-"}
            rows.append((condition, tuple(conclusion.split())))
        blocks[name] = rows
    return blocks


def fll_text(blocks) -> str:
    def term(t, kind, a, b):
        return f"  term: {t} Sigmoid {b} {a}" if kind == "sigmoid" else f"  term: {t} Gaussian {a} {b}"

    out = ["Engine: paper_oa_gr"]
    for name, low, high, terms in VARIABLES_IN:
        out += [f"InputVariable: {name}", "  enabled: true", f"  range: {low!r} {high!r}", "  lock-range: false"]
        out += [term(*t) for t in terms]
    for name, low, high, points, terms in VARIABLES_OUT:
        out += [f"OutputVariable: {name}", "  enabled: true", f"  range: {low!r} {high!r}",
                "  lock-range: false", "  aggregation: Maximum", f"  defuzzifier: Centroid {points - 1}",
                "  default: nan", "  lock-previous: false"]
        out += [term(*t) for t in terms]
    for name, rows in blocks.items():
        out += [f"RuleBlock: {name}", "  enabled: true", "  conjunction: Minimum", "  disjunction: Maximum",
                "  implication: Minimum", "  activation: General"]
        for condition, (u, omega) in rows:
            when = " and ".join(f"{v} is {t}" for v, t in condition.items())
            out.append(f"  rule: if {when} then u is {u} and omega is {omega}")
    return "\n".join(out) + "\n"


def situations(rows: int) -> dict:
    # Inside every universe: fuzzylite does not clamp inputs, bbfm does.
    rng = np.random.default_rng(16)
    return {
        "d_l": rng.uniform(0.1, 4.0, rows), "d_f": rng.uniform(0.1, 4.0, rows),
        "d_r": rng.uniform(0.1, 4.0, rows), "alpha": rng.uniform(-3.1, 3.1, rows),
        "rho": rng.uniform(0, 20, rows), "e_d": rng.uniform(-0.3, 0.3, rows),
    }


def timed(decide, rows: int, budget_s: float) -> float:
    """Microseconds per decision over as many of the rows as fit in about `budget_s`."""
    start = time.perf_counter()
    done = 0
    while done < rows and (done < 20 or time.perf_counter() - start < budget_s):
        decide(done)
        done += 1
    return (time.perf_counter() - start) / done * 1e6


def pyfuzzylite_decider(fll: str, data):
    import fuzzylite as fl

    engine = fl.FllImporter().from_string(fll)
    variables = [engine.input_variable(n) for n in INPUTS[:5]]
    u, omega = engine.output_variable("u"), engine.output_variable("omega")

    def decide(r):
        for v in variables:
            v.value = float(data[v.name][r])
        engine.process()
        return float(np.ravel(u.value)[0]), float(np.ravel(omega.value)[0])

    return decide


def skfuzzy_decider(blocks, data):
    import skfuzzy as fuzz

    def mf(kind, a, b, grid):
        return fuzz.sigmf(grid, b, a) if kind == "sigmoid" else fuzz.gaussmf(grid, a, b)

    inputs = {}
    for name, low, high, terms in VARIABLES_IN:
        grid = np.linspace(low, high, 801)
        inputs[name] = (grid, {t: mf(k, a, b, grid) for t, k, a, b in terms})
    outputs = {}
    for name, low, high, points, terms in VARIABLES_OUT:
        grid = np.linspace(low, high, points)
        outputs[name] = (grid, {t: mf(k, a, b, grid) for t, k, a, b in terms})
    rules = [rule for rows in blocks.values() for rule in rows]

    def decide(r):
        degree = {}
        for name, (grid, terms) in inputs.items():
            x = float(np.clip(data[name][r], grid[0], grid[-1]))
            degree[name] = {t: fuzz.interp_membership(grid, values, x) for t, values in terms.items()}
        u_grid, u_terms = outputs["u"]
        w_grid, w_terms = outputs["omega"]
        u_set, w_set = np.zeros_like(u_grid), np.zeros_like(w_grid)
        for condition, (u, omega) in rules:
            strength = min(degree[v][t] for v, t in condition.items())
            u_set = np.fmax(u_set, np.fmin(strength, u_terms[u]))
            w_set = np.fmax(w_set, np.fmin(strength, w_terms[omega]))
        return fuzz.defuzz(u_grid, u_set, "centroid"), fuzz.defuzz(w_grid, w_set, "centroid")

    return decide


def simpful_decider(blocks, data):
    import simpful as sf

    system = sf.FuzzySystem(show_banner=False, verbose=False)

    def fuzzy_set(t, kind, a, b):
        function = sf.Sigmoid_MF(c=b, a=a) if kind == "sigmoid" else sf.Gaussian_MF(mu=a, sigma=b)
        return sf.FuzzySet(function=function, term=t)

    for name, low, high, terms in VARIABLES_IN:
        system.add_linguistic_variable(
            name, sf.LinguisticVariable([fuzzy_set(*t) for t in terms], universe_of_discourse=[low, high]))
    for name, low, high, _, terms in VARIABLES_OUT:
        system.add_linguistic_variable(
            name, sf.LinguisticVariable([fuzzy_set(*t) for t in terms], universe_of_discourse=[low, high]))
    texts = []
    for rows in blocks.values():
        for condition, (u, omega) in rows:
            when = " AND ".join(f"({v} IS {t})" for v, t in condition.items())
            texts += [f"IF {when} THEN (u IS {u})", f"IF {when} THEN (omega IS {omega})"]
    system.add_rules(texts)

    def decide(r):
        for name in INPUTS[:5]:
            system.set_variable(name, float(data[name][r]))
        return system.Mamdani_inference(["u", "omega"], subdivisions=861)

    return decide


def main(argv) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rows", type=int, default=1_000_000, help="rows for decide_many")
    parser.add_argument("--budget", type=float, default=3.0, help="seconds per slow library")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv[1:])
    blocks = rule_tables()
    fll = fll_text(blocks)
    data = situations(args.rows)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "paper_oa_gr.fll"
        path.write_text(fll)
        same_fll = bbfm.Controller.load(path, profile="pyfuzzylite")
    paper = bbfm.Controller.load(RULES)

    figures = {}
    rows = args.rows
    for name, make in [("pyfuzzylite 8 (FLL engine, scalar process)", lambda: pyfuzzylite_decider(fll, data)),
                       ("scikit-fuzzy (low-level API)", lambda: skfuzzy_decider(blocks, data)),
                       ("simpful (Mamdani_inference)", lambda: simpful_decider(blocks, data))]:
        try:
            decide = make()
        except ImportError as missing:
            print(f"SKIP: {name}: {missing}", file=sys.stderr)
            continue
        figures[name] = timed(decide, rows, args.budget)

    # Agreement on the FLL engine: pyfuzzylite and bbfm decide alike.
    try:
        check = pyfuzzylite_decider(fll, data)
        sample = {k: v[:200] for k, v in data.items()}
        ours = same_fll.decide_many({k: v for k, v in sample.items() if k != "e_d"})
        worst = max(abs(check(r)[1] - ours["omega"][r]) for r in range(200) if not math.isnan(ours["omega"][r]))
        print(f"pyfuzzylite vs bbfm on the same FLL, largest omega difference over 200 rows: {worst:.3g}",
              file=sys.stderr)
    except ImportError:
        pass

    fll_inputs = {k: v for k, v in data.items() if k != "e_d"}
    one = {k: [float(x) for x in v[:20000]] for k, v in data.items()}
    singles = len(one["d_l"])
    figures["bbfm decide (FLL engine, one call per decision)"] = timed(
        lambda r: same_fll.decide(**{k: one[k][r] for k in INPUTS[:5]}), singles, args.budget)
    start = time.perf_counter()
    same_fll.decide_many(fll_inputs)
    figures["bbfm decide_many (FLL engine)"] = (time.perf_counter() - start) / rows * 1e6
    figures["bbfm decide (rules/bbfm.bbfm, lexicographic)"] = timed(
        lambda r: paper.decide(**{k: one[k][r] for k in INPUTS}), singles, args.budget)
    start = time.perf_counter()
    paper.decide_many(data)
    figures["bbfm decide_many (rules/bbfm.bbfm, lexicographic)"] = (time.perf_counter() - start) / rows * 1e6

    base = figures["bbfm decide_many (FLL engine)"]
    if args.json:
        print(json.dumps(figures, indent=2))
        return 0
    print("| implementation | us per decision | decisions/s | x bbfm decide_many (FLL) |")
    print("|---|---|---|---|")
    for name, us in figures.items():
        print(f"| {name} | {us:.3g} | {1e6 / us:,.0f} | {us / base:,.0f}x |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
