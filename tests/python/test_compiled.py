"""Diagram.run(compiled=True): the schedule compiled (docs/compiled.md),
with the interpreter's arrays bit for bit and the command line's
--compiled log."""

import os

import numpy as np
import pytest

import blockflow
from conftest import read_csv, run_cli

FIG3 = "diagrams/fig3_smc_leso.yaml"


@pytest.fixture(autouse=True)
def own_cache(tmp_path, monkeypatch):
    # The engine reads the variable when a run asks for its library.
    monkeypatch.setenv("BLOCKFLOW_CACHE_DIR", str(tmp_path / "cache"))


@pytest.mark.parametrize("solver", [None, "ode4"])
def test_a_compiled_run_is_the_interpreters_bit_for_bit(solver):
    d = blockflow.load(FIG3)
    interpreted = d.run(t_end=5, solver=solver)
    compiled = d.run(t_end=5, solver=solver, compiled=True)
    assert not interpreted.compiled
    assert compiled.compiled
    assert np.array_equal(interpreted.t, compiled.t)
    assert np.array_equal(interpreted.values, compiled.values)


def test_a_compiled_run_is_the_command_lines(tmp_path):
    out = tmp_path / "fig3.csv"
    run_cli("run", FIG3, "--t-end", "3", "--compiled", "--out", str(out), "--stats", "none")
    r = blockflow.load(FIG3).run(t_end=3, compiled=True)
    columns, t, values = read_csv(out)
    assert np.array_equal(r.t, t)
    assert np.array_equal(r.values, values)


def test_without_a_compiler_the_run_is_interpreted(monkeypatch, tmp_path):
    monkeypatch.setenv("BLOCKFLOW_CXX", str(tmp_path / "no-such-compiler"))
    monkeypatch.setenv("BLOCKFLOW_CACHE_DIR", str(tmp_path / "other-cache"))
    d = blockflow.load(FIG3)
    r = d.run(t_end=2, compiled=True)
    assert not r.compiled
    assert np.array_equal(r.values, d.run(t_end=2).values)
