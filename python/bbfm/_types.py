"""The package's plain Python types: diagnostics and the errors it raises."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import List, Optional, Tuple


@dataclass(frozen=True)
class Diagnostic:
    """One finding of bbfm's front end or linter, as `bbfm check` and `bbfm lint` report it.

    `line` and `column` are 1-based and point at the start of the span;
    `rendered` is the rustc-style text the CLI prints (with the source line and carets).
    """

    code: str
    """Stable code, e.g. ``E0102`` or ``L005``."""
    name: str
    """Stable kebab-case name, e.g. ``unknown-term``."""
    severity: str
    """``"error"``, ``"warning"`` or ``"note"``."""
    message: str
    file: str
    line: int
    column: int
    end_line: int
    end_column: int
    label: str
    """What the carets under the span say."""
    help: Optional[str]
    notes: List[Tuple[str, int, int]] = field(default_factory=list)
    """Further places: (what it is, line, column)."""
    rendered: str = ""

    def is_error(self) -> bool:
        return self.severity == "error"

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}: {self.severity}[{self.code}]: {self.message}"


class RuleError(Exception):
    """A file with errors: `diagnostics` holds every diagnostic of it (errors and warnings)."""

    def __init__(self, message: str, diagnostics: List[Diagnostic]):
        super().__init__(message)
        self.diagnostics: List[Diagnostic] = list(diagnostics)

    @property
    def errors(self) -> List[Diagnostic]:
        return [d for d in self.diagnostics if d.is_error()]


class InputError(ValueError):
    """NaN inputs given to `Controller.decide_many` (with ``nan="raise"``, the default).

    `cells` lists every NaN cell as (row, input name), in row order; nothing was decided,
    as `bbfm eval --csv` decides nothing for a table with a bad cell.
    """

    def __init__(self, message: str, cells: List[Tuple[int, str]]):
        super().__init__(message)
        self.cells: List[Tuple[int, str]] = list(cells)
