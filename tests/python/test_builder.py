"""Builder: diagrams built in code, with the loader's checks, and saved as
YAML (docs/python.md)."""

import math

import numpy as np
import pytest

import blockflow


def lag(tau=0.5):
    """x' = (1 - x) / tau from x(0) = 0: x(t) = 1 - exp(-t / tau)."""
    b = blockflow.Builder("lag", t_end=2, log_dt=0.1, solver={"type": "cvode", "rtol": 1e-10, "atol": 1e-12})
    b.parameter("tau", tau)
    b.add("one", "constant", value=1)
    b.add("error", "sum", signs="+-")
    b.add("rate", "gain", k="= 1 / tau")
    b.add("x", "integrator")
    b.connect("one.y", "error.u0").connect("x.y", "error.u1")
    b.connect("error.y", "rate.u").connect("rate.y", "x.u")
    b.log("x.y")
    return b


def test_a_built_lag_follows_its_closed_form():
    r = lag(0.5).build().run()
    x = r["x.y"][:, 0]
    assert np.allclose(r.t, np.arange(21) * 0.1, rtol=0, atol=1e-12)
    assert np.max(np.abs(x - (1 - np.exp(-r.t / 0.5)))) < 1e-7
    # The parameter is used: another tau gives another closed form.
    x2 = lag(0.25).build().run()["x.y"][:, 0]
    assert abs(x2[-1] - (1 - math.exp(-2 / 0.25))) < 1e-7


def test_to_yaml_is_a_file_that_loads_to_the_same_run(tmp_path):
    b = lag()
    path = tmp_path / "lag.yaml"
    text = b.to_yaml(path)
    assert path.read_text() == text
    assert "blocks:" in text and "one.y -> error.u0" in text
    built = b.build().run()
    loaded = blockflow.load(str(path)).run()
    assert np.array_equal(built.values, loaded.values)
    assert np.array_equal(built.t, loaded.t)
    # And the diagram's own to_yaml() gives the same text.
    assert b.build().to_yaml() == text


def test_numbers_are_written_so_that_they_read_back_bit_for_bit():
    values = [0.1, 1 / 3, 2.0 ** -1074, 1e308, -0.0, 123456789.123456789]
    b = blockflow.Builder("exact", t_end=0.1)
    b.add("c", "constant", value=np.array(values))
    b.log("c.y")
    r = b.build().run()
    got = r["c.y"][0]
    assert [v.hex() for v in got] == [v.hex() for v in values]


def test_mistakes_are_the_loaders_errors_at_lines_of_the_yaml():
    b = lag()
    b.add("g", "gian", k=1)
    b.add("h", "gain", kk=2)
    with pytest.raises(blockflow.DiagramError) as info:
        b.build()
    lines = b.to_yaml().splitlines()
    kinds = {}
    for p in info.value.errors:
        kinds[p.kind] = lines[p.line - 1]
    assert "gian" in kinds["unknown-block-type"]
    assert "kk" in kinds["unknown-parameter"]
    with pytest.raises(ValueError, match="twice"):
        b.add("g", "gain")


def test_hostile_text_stays_text():
    # A description and a value that look like YAML stay one string each;
    # an id that is not one is refused, never turned into another block.
    sneaky = "x\nblocks: {evil: {type: constant}}\n"
    b = blockflow.Builder("hostile", description=sneaky, t_end=0.1)
    b.add("c", "constant", value=1)
    b.log("c.y")
    d = b.build()
    assert d.description.strip() == sneaky.strip() or d.description == sneaky
    assert d.blocks == ["c"]
    bad = blockflow.Builder("bad", t_end=0.1)
    bad.add('x": 1}\nevil', "constant", value=1)
    with pytest.raises(blockflow.DiagramError):
        bad.build()
    with pytest.raises(TypeError, match="cannot write"):
        blockflow.Builder().add("c", "constant", value=object()).to_yaml()
    # A list that holds itself is refused, not followed until the stack ends.
    loop = [1.0]
    loop.append(loop)
    with pytest.raises(ValueError, match="levels deep"):
        blockflow.Builder().add("c", "constant", value=loop).to_yaml()
    with pytest.raises(ValueError, match="levels deep"):
        blockflow.sweep({"diagram": "diagrams/fig3_smc_leso.yaml", "grid": {"ctrl.k": loop}})


def test_matrices_from_numpy_build_a_state_space_plant():
    # x'' = -omega^2 x from x(0) = 1: x(t) = cos(omega t), x'(t) = -omega sin(omega t).
    omega = 3.0
    b = blockflow.Builder("oscillator", t_end=2, log_dt=0.05,
                          solver={"type": "cvode", "rtol": 1e-11, "atol": 1e-12})
    b.add("zero", "constant", value=0)
    b.add("plant", "state_space", A=np.array([[0.0, 1.0], [-omega ** 2, 0.0]]), B=np.array([[0.0], [1.0]]),
          C=np.eye(2), initial=np.array([1.0, 0.0]))
    b.connect("zero.y", "plant.u")
    b.log("plant.y")
    r = b.build().run()
    assert r["plant.y"].shape == (41, 2)
    assert np.max(np.abs(r["plant.y"][:, 0] - np.cos(omega * r.t))) < 1e-8
    assert np.max(np.abs(r["plant.y"][:, 1] + omega * np.sin(omega * r.t))) < 1e-7
    assert "A: [[0, 1], [-9, 0]]" in b.to_yaml()
