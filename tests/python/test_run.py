"""load() and Diagram.run(): the command line's runs, bit for bit, and the
Result's arrays (docs/python.md)."""

import gc
import os

import numpy as np
import pytest

import blockflow
from conftest import read_csv, run_cli

FIG3 = "diagrams/fig3_smc_leso.yaml"


def assert_same_as_cli(result, csv_path):
    columns, t, values = read_csv(csv_path)
    assert list(result.columns) == columns
    assert np.array_equal(result.t, t)
    # Bit for bit: equal doubles (NaN nowhere in these runs).
    assert np.array_equal(result.values, values)


@pytest.mark.parametrize("solver", [None, "ode45", "ode4"])
def test_figure3_is_the_command_lines_run_bit_for_bit(tmp_path, solver):
    out = tmp_path / "fig3.csv"
    args = ["run", FIG3, "--t-end", "10", "--out", str(out), "--stats", "none"]
    if solver:
        args += ["--set", "solver.type=" + solver]
    run_cli(*args)
    r = blockflow.load(FIG3).run(t_end=10, solver=solver)
    assert r.stop_reason == "t_end"
    assert r.t[-1] == 10.0
    assert_same_as_cli(r, out)


def test_overrides_and_overlays_are_the_command_lines(tmp_path):
    out = tmp_path / "ladrc.csv"
    run_cli("run", FIG3, "--params", "examples/ladrc_ctrl.params.yaml", "--set", "ctrl.omega_c=8",
            "--t-end", "3", "--out", str(out), "--stats", "none")
    d = blockflow.load(FIG3, set={"ctrl.omega_c": 8}, params=["examples/ladrc_ctrl.params.yaml"], t_end=3)
    assert d.t_end == 3
    assert_same_as_cli(d.run(), out)
    # A changed parameter changes the run (the test above could not pass by
    # ignoring set=).
    other = blockflow.load(FIG3, set={"ctrl.omega_c": 4}, params=["examples/ladrc_ctrl.params.yaml"], t_end=3).run()
    assert not np.array_equal(other["plant.angles"], d.run()["plant.angles"])


def test_a_port_is_a_samples_by_width_view_of_the_log():
    r = blockflow.load(FIG3).run(t_end=1)
    angles = r["plant.angles"]
    assert angles.shape == (len(r), 3)
    assert angles.dtype == np.float64
    # No copy: a strided view of the result's rows.
    assert np.shares_memory(angles, r.values)
    assert angles.strides == (8 * len(r.columns), 8)
    first = r.columns.index("plant.angles[0]")
    assert np.array_equal(angles, r.values[:, first:first + 3])
    assert np.array_equal(r["plant.angles[2]"], angles[:, 2])
    assert r["plant.angles[2]"].shape == (len(r),)
    assert not angles.flags.writeable
    with pytest.raises(ValueError):
        angles[0, 0] = 1.0
    # The arrays keep the result's memory alive.
    t = r.t
    expected = t.copy()
    del r, angles
    gc.collect()
    assert np.array_equal(t, expected)


def test_signals_that_are_not_logged_say_what_is():
    r = blockflow.load(FIG3).run(t_end=0.1)
    assert "plant.angles" in r and "plant.rates" not in r
    with pytest.raises(KeyError, match="plant.angles"):
        r["plant.rates"]
    with pytest.raises(KeyError):
        r["plant.angles[x]"]
    assert r.signals == ["plant.angles", "ctrl.u", "observer.z", "wind.d"]
    # log= logs other signals, as --log does.
    r2 = blockflow.load(FIG3, log=["plant.rates"]).run(t_end=0.1)
    assert r2.signals == ["plant.rates"]


def test_to_pandas_holds_every_channel_indexed_by_time():
    pandas = pytest.importorskip("pandas")
    r = blockflow.load(FIG3).run(t_end=0.5)
    frame = r.to_pandas()
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == list(r.columns)
    assert np.array_equal(frame.index.to_numpy(), r.t)
    assert np.array_equal(frame["plant.angles[1]"].to_numpy(), r["plant.angles[1]"])


def test_stats_are_the_solvers():
    r = blockflow.load(FIG3).run(t_end=1, solver="ode4")
    s = r.stats
    # ode4 at the diagram's step: four evaluations a step.
    assert s["steps"] > 0 and s["rhs_evaluations"] == 4 * s["steps"]
    assert s["major_steps"] >= len(r)
    assert r.solver == "ode4"


def test_errors_are_the_command_lines_each_with_its_place():
    bad = "tests/cli/three_mistakes.yaml"
    code, _, stderr = run_cli("check", bad, check=False)
    assert code == 2
    with pytest.raises(blockflow.DiagramError) as info:
        blockflow.load(bad)
    errors = info.value.errors
    assert len(errors) >= 3
    for p in errors:
        assert p.file.endswith("three_mistakes.yaml") and p.line > 0 and p.column > 0
        # The module's registry knows one more type than the program's.
        assert str(p).replace(" python_function,", "") in stderr
    kinds = {p.kind for p in errors}
    assert "unknown-block-type" in kinds and "unknown-parameter" in kinds
    # A bad --set is the loader's error too, naming the override.
    with pytest.raises(blockflow.DiagramError, match="did you mean 'k'"):
        blockflow.load(FIG3, set={"ctrl.kk": 1})
    with pytest.raises(blockflow.DiagramError) as missing:
        blockflow.load("no/such/diagram.yaml")
    assert missing.value.errors[0].kind


def test_a_failed_run_says_when_and_where_and_keeps_the_rows(tmp_path):
    diagram = "tests/cli/diverges.yaml"
    out = tmp_path / "diverges.csv"
    code, _, stderr = run_cli("run", diagram, "--out", str(out), check=False)
    assert code == 1
    with pytest.raises(blockflow.SimulationError) as info:
        blockflow.load(diagram).run()
    e = info.value
    assert e.block and e.block in stderr
    assert 0 < e.time < 10
    assert str(e) in stderr
    r = e.result
    assert r.stop_reason == "failed" and r.failure == str(e)
    assert len(r) > 0 and r.t[-1] <= e.time
    assert_same_as_cli(r, out)


def test_out_writes_the_csv_the_command_line_writes(tmp_path):
    mine, theirs = tmp_path / "py.csv", tmp_path / "cli.csv"
    run_cli("run", FIG3, "--t-end", "2", "--out", str(theirs), "--stats", "none")
    blockflow.load(FIG3, t_end=2).run(out=str(mine))
    assert mine.read_bytes() == theirs.read_bytes()
    # An input is never replaced: the diagram, an overlay, by run(out=) or save().
    overlay = "examples/ladrc_ctrl.params.yaml"
    with open(overlay, "rb") as f:
        before = f.read()
    with pytest.raises(blockflow.WriteError):
        blockflow.load(FIG3, t_end=0.1).run(out=os.path.abspath(FIG3))
    with pytest.raises(blockflow.WriteError):
        blockflow.load(FIG3, t_end=0.1, params=[overlay]).run(out=overlay)
    r = blockflow.load(FIG3, t_end=0.1, params=[overlay]).run()
    for path in (FIG3, overlay):
        with pytest.raises(blockflow.WriteError, match="input"):
            r.save(path, format="csv")
    with open(overlay, "rb") as f:
        assert f.read() == before


def test_the_gil_is_released_while_the_engine_runs():
    import threading
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    thread = threading.Thread(target=count)
    thread.start()
    try:
        d = blockflow.load(FIG3, t_end=200)
        before = counter[0]
        r = d.run(solver="ode4")
        during = counter[0] - before
    finally:
        stop.set()
        thread.join()
    assert r.stop_reason == "t_end"
    # Holding the GIL for the whole run would leave the thread no bytecode
    # to run until it returned (the check happens between bytecodes).
    assert during > 1000


def test_ctrl_c_stops_the_run_and_keeps_its_rows():
    import signal
    import threading
    d = blockflow.load(FIG3, t_end=1e6)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt) as info:
            d.run(solver="ode4")
    finally:
        timer.cancel()
    r = info.value.result
    assert r.stop_reason == "interrupted"
    assert 0 < r.t[-1] < 1e6
    # Python's own handler is back: Ctrl-C raises KeyboardInterrupt at once.
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(1000000):
            pass


def test_a_loaded_diagrams_yaml_is_its_file_unless_overridden():
    with open(FIG3, encoding="utf-8") as f:
        assert blockflow.load(FIG3).to_yaml() == f.read()
    with pytest.raises(ValueError, match="not what runs"):
        blockflow.load(FIG3, t_end=2).to_yaml()
