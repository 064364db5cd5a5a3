"""check, lint and RuleError: diagnostics arrive as Python objects."""

import pytest

import bbfm
from conftest import RULES, ROOT

CHECK = ROOT / "tests" / "data" / "check"


def test_a_clean_file_has_no_errors():
    assert [d for d in bbfm.check(RULES) if d.is_error()] == []


def test_check_gives_every_error_with_its_place(tmp_path):
    bad = tmp_path / "bad.bbfm"
    bad.write_text((CHECK / "E0102-term-one-edit-away.bbfm").read_text())
    found = bbfm.check(bad)
    errors = [d for d in found if d.is_error()]
    assert errors and errors[0].code == "E0102" and errors[0].name == "unknown-term"
    d = errors[0]
    assert d.severity == "error" and d.line >= 1 and d.column >= 1
    assert d.file == str(bad)
    assert f"{bad}:{d.line}:{d.column}" in d.rendered and "error[E0102]" in d.rendered
    assert str(d).startswith(f"{bad}:{d.line}:{d.column}: error[E0102]")


def test_every_check_fixture_reports_its_code():
    for path in sorted(CHECK.glob("E*.bbfm"))[:40]:
        code = path.name.split("-")[0]
        assert code in {d.code for d in bbfm.check(path)}, path


def test_loading_a_bad_file_raises_rule_error_with_its_diagnostics(tmp_path):
    bad = tmp_path / "bad.bbfm"
    bad.write_text((CHECK / "E0102-term-one-edit-away.bbfm").read_text())
    with pytest.raises(bbfm.RuleError) as caught:
        bbfm.Controller.load(bad)
    error = caught.value
    assert error.errors and error.errors[0].code == "E0102"
    assert str(error).startswith(f"{bad}:")
    assert all(isinstance(d, bbfm.Diagnostic) for d in error.diagnostics)


def test_unreadable_and_not_utf8_files(tmp_path):
    with pytest.raises(OSError, match="cannot read"):
        bbfm.Controller.load(tmp_path / "missing.bbfm")
    with pytest.raises(OSError, match="not a regular file"):
        bbfm.check(tmp_path)
    latin = tmp_path / "latin.bbfm"
    latin.write_bytes(b"input x in [0, 1] { caf\xe9 = triangle(0, 0.5, 1) }\n")
    with pytest.raises(bbfm.RuleError) as caught:
        bbfm.check(latin)
    assert caught.value.errors[0].line == 1


def test_garbage_is_diagnosed_not_crashed(tmp_path):
    for name, text in [
        ("empty.bbfm", ""),
        ("binary.fll", "\x00\x01Engine: \x7f"),
        ("half.fis", "[System]\nName='x'\nNumInputs=1\n"),
        ("half.fcl", "FUNCTION_BLOCK x\nVAR_INPUT\n"),
        ("nonsense.bbfm", "behaviour { { { ] ) =>\n" * 50),
    ]:
        path = tmp_path / name
        path.write_text(text)
        found = bbfm.check(path)
        assert all(isinstance(d, bbfm.Diagnostic) for d in found)
        with pytest.raises(bbfm.RuleError):
            bbfm.Controller.load(path)


def test_lint_findings_and_levels():
    fixtures = sorted((ROOT / "tests" / "data" / "lint").glob("L0[0-9][0-9]_*.bbfm"))
    assert fixtures
    path = fixtures[0]
    code = path.name.split("_")[0]
    findings = bbfm.lint(path)
    assert code in {d.code for d in findings}
    assert code not in {d.code for d in bbfm.lint(path, allow=[code])}
    denied = bbfm.lint(path, deny=[code])
    assert any(d.code == code and d.is_error() for d in denied)
    with pytest.raises(ValueError, match="not a lint"):
        bbfm.lint(path, allow=["L999"])
    assert bbfm.lint(path, max_findings=1)


def test_import_engine_reads_back():
    text = bbfm.import_engine(ROOT / "tests" / "data" / "fll" / "fan.fll")
    assert text.startswith("# Imported by bbfm")
    with_profile = bbfm.import_engine(
        ROOT / "tests" / "data" / "fll" / "fan.fll", profile="pyfuzzylite"
    )
    assert "pyfuzzylite" in with_profile
    with pytest.raises(ValueError, match="not a format"):
        bbfm.import_engine(RULES, format="xls")
    with pytest.raises(ValueError, match="imported engine"):
        bbfm.import_engine(RULES, profile="matlab")
