"""The scripts of examples/python run (without windows: MPLBACKEND=Agg),
draw their figures, and print the command line's numbers."""

import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import read_csv, run_cli, source

pytest.importorskip("matplotlib")


def run_example(name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, source("examples", "python", name), *args], capture_output=True,
                       text=True, env=env, timeout=600)
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_figure3_comparison_draws_the_three_controllers_runs(tmp_path):
    png = tmp_path / "fig3.png"
    printed = run_example("fig3_compare.py", str(png))
    assert png.stat().st_size > 10000 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    finals = dict((line.split()[0], [float(x) for x in line.split()[1:]])
                  for line in printed.splitlines() if not line.startswith("wrote"))
    assert set(finals) == {"smc_leso", "smc_neso", "ladrc"}
    for name, final in finals.items():
        out = tmp_path / (name + ".csv")
        run_cli("run", "diagrams/fig3_%s.yaml" % name, "--t-end", "10", "--out", str(out), "--stats", "none")
        columns, _, values = read_csv(out)
        first = columns.index("plant.angles[0]")
        assert final == list(values[-1, first:first + 3])


def test_the_sweep_histogram_is_of_the_command_lines_runs(tmp_path):
    png = tmp_path / "hist.png"
    printed = run_example("sweep_histogram.py", str(png), "0:40")
    assert png.stat().st_size > 10000
    fields = printed.split()
    mean = float(fields[fields.index("mean") + 1])
    summary = tmp_path / "case2.summary.csv"
    run_cli("sweep", "diagrams/paper/case2_smc_leso.sweep.yaml", "--runs", "0:40", "--out", str(summary), "--quiet")
    with open(summary) as f:
        header = f.readline().strip().split(",")
        rows = [line.split(",") for line in f if not line.startswith("#")]
    k = header.index("rms_error_roll")
    errors = np.degrees([float(r[k]) for r in rows if r[-1].strip() == '"ok"'])
    assert len(errors) == 40
    assert mean == np.mean(errors)
