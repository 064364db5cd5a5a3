"""Paths shared by the package's tests: the repository, its bundled files and the CLI."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RULES = ROOT / "rules" / "bbfm.bbfm"
PLUS = ROOT / "rules" / "bbfm-plus.bbfm"


def bbfm_binary() -> Path:
    """The bbfm CLI: $BBFM_BIN, else the build `cargo test` leaves in target/."""
    given = os.environ.get("BBFM_BIN")
    if given:
        return Path(given)
    for build in ("release", "debug"):
        path = ROOT / "target" / build / "bbfm"
        if path.is_file():
            return path
    found = shutil.which("bbfm")
    if found:
        return Path(found)
    pytest.fail("no bbfm binary: run `cargo build` first or set BBFM_BIN")


def run_cli(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(bbfm_binary()), *args], cwd=cwd, capture_output=True, text=True
    )


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """With BBFM_REQUIRE_PYTHON=1 (CI) a skipped test fails: nothing is skipped there."""
    outcome = yield
    report = outcome.get_result()
    if report.skipped and os.environ.get("BBFM_REQUIRE_PYTHON") == "1":
        report.outcome = "failed"
        report.longrepr = f"skipped under BBFM_REQUIRE_PYTHON=1: {report.longrepr}"
