"""bbfm from Python: behaviour-based fuzzy controllers as fast Python objects.

    >>> import bbfm
    >>> c = bbfm.Controller.load("rules/bbfm.bbfm")
    >>> c.decide(d_l=4, d_f=0.6, d_r=1.2, alpha=0.5, rho=6, e_d=-0.05)
    {'u': ..., 'omega': ...}

`Controller.decide_many` decides NumPy arrays in one call with the GIL released,
on the same batch path as `bbfm eval --csv`; `check` and `lint` give diagnostics
as `Diagnostic` objects; `simulate` runs the simulator as `bbfm sim --json` does.
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Optional, Sequence, Union

from . import _bbfm
from ._bbfm import Controller
from ._types import Diagnostic, InputError, RuleError

__all__ = [
    "Controller",
    "Diagnostic",
    "InputError",
    "RuleError",
    "check",
    "lint",
    "simulate",
    "import_engine",
    "runs_frame",
]
__version__: str = _bbfm.__version__

PathLike = Union[str, "os.PathLike[str]"]


def check(path: PathLike) -> List[Diagnostic]:
    """Every diagnostic of the front end (syntax, names, value checks) for a rule file
    or an imported engine (`.bbfm`, `.fll`, `.fis`, `.fcl`), as `bbfm check` reports them.

    Returns the list (empty for a clean file); raises `OSError` for a file that cannot
    be read and `RuleError` for one that is not UTF-8.
    """
    return list(_bbfm.check(os.fspath(path)))


def lint(
    path: PathLike,
    allow: Sequence[str] = (),
    warn: Sequence[str] = (),
    deny: Sequence[str] = (),
    max_findings: int = 100,
) -> List[Diagnostic]:
    """The front end's diagnostics (errors first) and the linter's findings, as `bbfm lint`.

    `allow`, `warn` and `deny` take lint codes or names (`deny=["warnings"]` makes every
    warning an error); an unknown one raises `ValueError` with a did-you-mean.
    """
    return list(_bbfm.lint(os.fspath(path), list(allow), list(warn), list(deny), max_findings))


def simulate(
    scenarios: Union[PathLike, Sequence[PathLike]],
    controller: Union[Controller, PathLike],
    runs: Optional[int] = None,
    seed: Optional[int] = None,
) -> Dict[str, Any]:
    """Drive the simulated robot with `controller` in each scenario file, as `bbfm sim --json`.

    `runs` per scenario defaults to the scenario's own `runs` (15 in every bundled
    scenario, the paper's); run k has seed `seed + k` (default: the scenario's seed).
    Returns ``{"runs": [...], "summary": [...]}`` with exactly the numbers `bbfm sim
    --json` prints for the same arguments. Runs go in parallel on every core, with the
    GIL released; the results do not depend on the number of threads.
    """
    if isinstance(scenarios, (str, os.PathLike)):
        scenarios = [scenarios]
    if not isinstance(controller, Controller):
        controller = Controller.load(os.fspath(controller))
    text = _bbfm.simulate([os.fspath(s) for s in scenarios], controller, runs, seed)
    return json.loads(text)


def runs_frame(result: Dict[str, Any]):
    """The runs of a `simulate` result as a pandas DataFrame (needs pandas)."""
    import pandas  # noqa: PLC0415 - optional dependency

    return pandas.DataFrame(result["runs"])


def import_engine(
    path: PathLike, format: Optional[str] = None, profile: Optional[str] = None
) -> str:
    """Another tool's controller (fuzzylite `.fll`, MATLAB `.fis`, IEC 61131-7 `.fcl`) as
    bbfm rule-file text that reads back to the same controller, as `bbfm import`.

    `format` overrides the extension (fll, fis, fcl); `profile` (fuzzylite, pyfuzzylite,
    matlab) writes the engine under that tool's conventions. Raises `RuleError` for a
    file with errors.
    """
    return _bbfm.import_engine(os.fspath(path), format, profile)
