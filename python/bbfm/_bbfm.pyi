"""Type stubs of bbfm's native module (the package re-exports `Controller`)."""

from os import PathLike
from typing import Any, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

from ._types import Diagnostic

__version__: str

_Path = Union[str, PathLike[str]]

class InputInfo(TypedDict):
    name: str
    universe: Tuple[float, float]
    terms: List[str]

class OutputInfo(TypedDict):
    name: str
    universe: Tuple[float, float]
    step: float
    points: int
    terms: List[str]

class BehaviourInfo(TypedDict):
    name: str
    priority: Optional[int]
    threshold: float
    rules: int
    outputs: List[str]

class Controller:
    """A controller loaded from a `.bbfm` rule file or an imported `.fll`, `.fis` or
    `.fcl` engine, checked and compiled."""

    @staticmethod
    def load(
        path: _Path,
        fusion: Optional[str] = None,
        profile: Optional[Literal["fuzzylite", "pyfuzzylite", "matlab"]] = None,
        params: Optional[Mapping[str, float]] = None,
    ) -> "Controller":
        """Load, check and compile a controller file.

        `fusion` selects one of the file's named fusions (`fusion NAME: ...`) instead of
        its default; `profile` reads an imported engine under another tool's conventions;
        `params` sets the file's tunable `param` values by name, written into its text as
        `bbfm tune` writes them (4 significant digits, kept inside each range).
        Raises `bbfm.RuleError` (carrying every diagnostic) for a file with errors,
        `OSError` for one that cannot be read, `ValueError` for an unknown fusion or a
        profile that does not apply.
        """
    @property
    def path(self) -> str: ...
    @property
    def inputs(self) -> List[InputInfo]:
        """Every input in input order, with its universe and terms."""
    @property
    def outputs(self) -> List[OutputInfo]:
        """Every output with its universe, grid step, grid size and terms."""
    @property
    def behaviours(self) -> List[BehaviourInfo]:
        """Every behaviour in the file's order; priority 0 is the fusion's first."""
    def decide(self, **inputs: float) -> Dict[str, float]:
        """One decision: every input by name -> every output by name.

        An input outside its universe is clamped to it (as `bbfm eval` does); a NaN
        input raises `ValueError`; a missing or unknown name raises `KeyError`.
        State carries between calls as in a running controller (only an imported
        engine's lock-previous outputs have any).
        """
    def decide_many(
        self,
        data: Union[Mapping[str, npt.ArrayLike], npt.ArrayLike],
        columns: Optional[Sequence[str]] = None,
        nan: Literal["raise", "propagate"] = "raise",
    ) -> Dict[str, npt.NDArray[np.float64]]:
        """Decisions for many rows on the batch path of `bbfm eval --csv`.

        `data` is a mapping of every input name to a 1-D array (a dict, a pandas
        DataFrame), or a 2-D array of rows with `columns` naming its columns. Returns
        each output's 1-D float64 array. The rows are decided in order on a fresh
        engine with the GIL released, bit for bit what `bbfm eval --csv` gives for the
        same rows. A NaN input (`nan="raise"`) raises `bbfm.InputError` naming every
        NaN cell and decides nothing, as the CLI refuses a table with a bad cell;
        `nan="propagate"` gives those rows NaN outputs instead.
        """
    def trace(self, **inputs: float) -> Dict[str, Any]:
        """One decision with everything that led to it, as `bbfm eval --trace --json`:
        inputs (given, used, clamped), per behaviour its rules' strengths, per output
        the fusion stages and the value."""
    def membership(self, variable: str, term: str, xs: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """The membership of each of `xs` in `variable`'s `term` (an input or an output),
        in the shape of `xs`."""
    def export(self, format: Literal["fll", "fcl", "c"], prefix: Optional[str] = None) -> str:
        """The controller as fuzzylite FLL, IEC 61131-7 FCL or a C99 header (`prefix`
        names the C symbols; default: the file stem), as `bbfm export --to FORMAT`.
        Raises `ValueError` naming what the format cannot say."""

def check(path: _Path) -> List[Diagnostic]: ...
def lint(
    path: _Path, allow: List[str], warn: List[str], deny: List[str], max_findings: int
) -> List[Diagnostic]: ...
def simulate(
    scenarios: List[str], controller: Controller, runs: Optional[int], seed: Optional[int]
) -> str: ...
def import_engine(path: _Path, format: Optional[str], profile: Optional[str]) -> str: ...
