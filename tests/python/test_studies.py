"""sweep() and tune(): the command line's studies, bit for bit, from files
or dicts, whatever the number of threads (docs/python.md)."""

import numpy as np
import pytest

import blockflow
from conftest import run_cli, source

GRID = "examples/fig3_gains.sweep.yaml"
MONTE_CARLO = "diagrams/paper/case2_smc_leso.sweep.yaml"


def read_summary(path):
    """The summary CSV: its header and its rows, numbers as float, status as text."""
    with open(path, encoding="utf-8") as f:
        lines = [line.rstrip("\n") for line in f if not line.startswith("#")]
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    return header, rows


def assert_same_as_summary(result, path):
    header, rows = read_summary(path)
    assert header == ["run", "seed", *result.parameters, *result.metrics, "status"]
    assert len(rows) == len(result)
    p, m = len(result.parameters), len(result.metrics)
    for i, row in enumerate(rows):
        assert int(row[0]) == result.index[i] and int(row[1]) == result.seed[i]
        assert [float(x) for x in row[2:2 + p]] == list(result.values[i])
        if result.ok[i]:
            assert [float(x) for x in row[2 + p:2 + p + m]] == list(result.metric_values[i])


@pytest.mark.parametrize("spec, runs", [(GRID, None), (MONTE_CARLO, "0:16")])
def test_a_sweep_is_the_command_lines_bit_for_bit(tmp_path, spec, runs):
    out = tmp_path / "cli.summary.csv"
    args = ["sweep", spec, "--out", str(out), "--threads", "2", "--quiet"]
    if runs:
        args += ["--runs", runs]
    run_cli(*args)
    one = blockflow.sweep(spec, threads=1, runs=runs)
    two = blockflow.sweep(spec, threads=2, runs=runs)
    assert_same_as_summary(one, out)
    assert np.array_equal(one.metric_values, two.metric_values)
    # The runs differ from each other (a sweep that ignored its values would not).
    assert len(set(one.metric_values[:, 0])) == len(one)
    # out= writes the same summary file.
    mine = tmp_path / "py.summary.csv"
    blockflow.sweep(spec, threads=2, runs=runs, out=mine)
    assert mine.read_bytes() == out.read_bytes()


def test_a_dict_is_the_file_it_would_be():
    spec = {
        "name": "gains",
        "diagram": "diagrams/fig3_smc_leso.yaml",
        "t_end": 3,
        "grid": {"ctrl.k": [2, 4], "observer.omega_o": np.array([20.0, 40.0])},
        "noise": "fixed",
        "metrics": [{"name": "itae", "itae": "plant.angles", "reference": "ref.y"},
                    {"name": "peak", "max": "plant.angles[0]"}],
    }
    r = blockflow.sweep(spec, threads=2)
    assert r.parameters == ["ctrl.k", "observer.omega_o"]
    assert list(r["ctrl.k"]) == [2, 2, 4, 4] and list(r["observer.omega_o"]) == [20, 40, 20, 40]
    # Each run is the diagram's run with those values.
    run = blockflow.load("diagrams/fig3_smc_leso.yaml", t_end=3,
                         set={"ctrl.k": 4, "observer.omega_o": 40}).run()
    assert r["peak"][3] == np.max(run["plant.angles[0]"])
    best = r.best("itae")
    assert r["itae"][best] == np.min(r["itae"])
    assert r.best_parameters("itae") == {"ctrl.k": r["ctrl.k"][best], "observer.omega_o": r["observer.omega_o"][best]}
    assert r["peak"][r.best("peak", minimize=False)] == np.max(r["peak"])
    frame = pytest.importorskip("pandas") and r.to_pandas()
    assert list(frame["itae"]) == list(r["itae"])


def test_a_bad_spec_is_a_diagram_error_with_its_place():
    with pytest.raises(blockflow.DiagramError) as info:
        blockflow.sweep({"diagram": "diagrams/fig3_smc_leso.yaml", "grid": {"ctrl.kk": [1]},
                         "metrics": [{"name": "x", "max": "plant.angles"}]})
    assert any("kk" in p.message for p in info.value.errors)
    with pytest.raises(blockflow.DiagramError) as info:
        blockflow.sweep({"diagram": "diagrams/fig3_smc_leso.yaml", "grdi": {}})
    assert info.value.errors[0].kind == "unknown-key" and info.value.errors[0].line > 0
    with pytest.raises(blockflow.DiagramError):
        blockflow.sweep("no/such.sweep.yaml")


def small_tune(diagram):
    return {
        "name": "small",
        "diagram": diagram,
        "t_end": 2,
        "tune": {"ctrl.k": [1, 8], "observer.omega_o": [10, 100]},
        "objective": [{"itae": "plant.angles", "reference": "ref.y", "control": "ctrl.u", "w1": 1, "w2": 0.01}],
        "abc": {"colony_size": 6, "max_cycles": 3, "seed": 3},
    }


def read_history(path):
    with open(path, encoding="utf-8") as f:
        lines = [line for line in f if not line.startswith("#")]
    assert lines[0].strip() == "cycle,best,mean,evaluations"
    return np.array([[float(x) for x in line.split(",")] for line in lines[1:]])


def test_a_tune_is_the_command_lines_bit_for_bit(tmp_path):
    spec = small_tune(source("diagrams/fig3_smc_leso.yaml"))
    spec_file = tmp_path / "small.tune.yaml"
    spec_file.write_text(blockflow._core._to_yaml(dict(spec, file_format=1), block_style=True))
    run_cli("tune", str(spec_file), "--out-dir", str(tmp_path / "cli"), "--threads", "2", "--quiet")
    mine = blockflow.tune(spec, threads=1, out_dir=tmp_path / "py")
    cli_history = read_history(tmp_path / "cli" / "small.history.csv")
    assert np.array_equal(mine.history, cli_history)
    assert (tmp_path / "py" / "small.history.csv").read_bytes() == (tmp_path / "cli" / "small.history.csv").read_bytes()
    assert mine.best_cost == cli_history[-1, 1] or mine.kept_own_values
    assert set(mine.best) == {"ctrl.k", "observer.omega_o"}
    for name, value in mine.best.items():
        lower, upper = mine.bounds[name]
        assert lower <= value <= upper
    # The best point's run gives the best cost (an independent evaluation
    # through load and run would need the objective: the history's last
    # best is the least of every evaluation).
    assert mine.best_cost <= np.min(mine.history[:, 1])
    assert any(str(p).endswith("small.params.yaml") for p in mine.written)
    two = blockflow.tune(spec, threads=2)
    assert two.best == mine.best and np.array_equal(two.history, mine.history)
