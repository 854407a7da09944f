"""run_tests(): diagram tests from Python, as `blockflow test` runs them
(docs/python.md)."""

import pytest

import blockflow
from conftest import run_cli, source

PASSING = "diagrams/tests/pid_msd.test.yaml"


def without_times(text):
    # Each file's line ends with its wall time, "(0.0044 s)".
    return [line.rsplit(" (", 1)[0] for line in text.splitlines()]


def test_a_passing_file_reports_what_the_command_prints():
    report = blockflow.run_tests(PASSING, check=True)
    assert report.passed and report.exit_code == 0 and report.files == 1
    _, text, _ = run_cli("test", PASSING)
    assert without_times(report.text) == without_times(text)
    (result,) = report.results
    assert result["passed"] and len(result["expectations"]) == 3
    assert all(e["passed"] and e["line"] > 0 for e in result["expectations"])


def test_a_failing_expectation_fails_check_with_the_report(tmp_path):
    # pid_msd overshoots by 17.1 %: a bound of 5 % fails, the final value passes.
    failing = tmp_path / "strict.test.yaml"
    failing.write_text(
        "file_format: 1\n"
        "name: strict\n"
        "diagram: %s\n"
        "expect:\n"
        "  - {final: position.y, value: 1, tol: 1e-3}\n"
        "  - {overshoot: position.y, target: 1, max_percent: 5}\n" % source("diagrams/examples/pid_msd.yaml"))
    report = blockflow.run_tests(str(failing))
    assert report.exit_code == 1 and not report.passed
    assert [e["passed"] for e in report.results[0]["expectations"]] == [True, False]
    code, text, _ = run_cli("test", str(failing), check=False)
    assert code == 1 and without_times(report.text) == without_times(text)
    with pytest.raises(AssertionError, match="overshoot"):
        blockflow.run_tests(str(failing), check=True)


def test_no_test_file_is_bad_input(tmp_path):
    with pytest.raises(blockflow.DiagramError, match="no \\*.test.yaml"):
        blockflow.run_tests(str(tmp_path))
