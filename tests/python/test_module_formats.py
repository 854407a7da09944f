"""Logs written from the module (Diagram.run(out=), Result.save(),
sweep(out=)) in CSV, MAT and HDF5: what `blockflow run --out` writes, read
back bit for bit (docs/python.md, docs/outputs.md)."""

import numpy as np
import pytest

import blockflow
from conftest import run_cli
from test_log_formats import check_h5, check_mat5, check_mat73

FIG3 = "diagrams/fig3_smc_leso.yaml"
FAILING = "tests/failing_runs/diverging_servo.yaml"


def test_run_out_and_save_write_every_format(tmp_path):
    r = blockflow.load(FIG3, t_end=2).run(out=str(tmp_path / "run.h5"))
    check_h5(tmp_path / "run.h5", r.columns, r.t, r.values)
    r.save(tmp_path / "run.mat")
    check_mat73(tmp_path / "run.mat", r.columns, r.t, r.values)
    r.save(tmp_path / "run5.mat", format="mat5")
    check_mat5(tmp_path / "run5.mat", r.columns, r.t, r.values)
    # The CSV is the command line's, byte for byte.
    r.save(tmp_path / "run.csv")
    run_cli("run", FIG3, "--t-end", "2", "--out", str(tmp_path / "cli.csv"), "--stats", "none")
    assert (tmp_path / "run.csv").read_bytes() == (tmp_path / "cli.csv").read_bytes()
    with pytest.raises(blockflow.DiagramError, match="xlsx"):
        r.save(tmp_path / "run.xlsx")
    with pytest.raises(blockflow.WriteError):
        r.save(tmp_path / "run.csv" / "below_a_file.h5")


def test_a_failed_runs_rows_are_saved_with_its_reason(tmp_path):
    h5py = pytest.importorskip("h5py")
    with pytest.raises(blockflow.SimulationError) as info:
        blockflow.load(FAILING).run()
    r = info.value.result
    r.save(tmp_path / "mine.h5")
    run_cli("run", FAILING, "--out", str(tmp_path / "cli.h5"), check=False)
    check_h5(tmp_path / "mine.h5", r.columns, r.t, r.values)
    with h5py.File(tmp_path / "mine.h5", "r") as mine, h5py.File(tmp_path / "cli.h5", "r") as cli:
        assert mine.attrs["stopped"] == cli.attrs["stopped"]
        assert np.array_equal(mine["t"][()], cli["t"][()])


def test_a_sweep_summary_in_hdf5_holds_the_runs(tmp_path):
    h5py = pytest.importorskip("h5py")
    s = blockflow.sweep("examples/fig3_gains.sweep.yaml", threads=2, out=tmp_path / "s.h5",
                        save_runs=tmp_path / "runs", format="h5")
    with h5py.File(tmp_path / "s.h5", "r") as f:
        for j, name in enumerate(s.metrics):
            assert np.array_equal(f[name][()].ravel(), s.metric_values[:, j])
    saved = sorted(p.name for p in (tmp_path / "runs").iterdir())
    assert len(saved) == len(s) and all(name.endswith(".h5") for name in saved)
