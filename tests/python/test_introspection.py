"""blockflow.blocks(), solvers() and Diagram.graph(): what the command line's
`blocks`, `solvers` and `graph` show, as data (docs/python.md)."""

import shutil

import pytest

import blockflow
from conftest import run_cli

FIG3 = "diagrams/fig3_smc_leso.yaml"


def test_blocks_are_the_programs_types_and_python_function():
    _, listing, _ = run_cli("blocks")
    cli_types = [line.split()[0] for line in listing.splitlines() if line.strip()]
    types = [d["type"] for d in blockflow.blocks()]
    assert sorted(types) == sorted(cli_types + ["python_function"])
    gain = next(d for d in blockflow.blocks() if d["type"] == "gain")
    k = next(p for p in gain["parameters"] if p["name"] == "k")
    assert k["type"] == "matrix" and k["default"] == "1" and k["unit"] == "any"
    assert [p["name"] for p in gain["inputs"]] == ["u"] and [p["name"] for p in gain["outputs"]] == ["y"]
    assert "y = k u" in gain["equations"]
    # Every descriptor's maths is what `blockflow blocks TYPE` prints.
    for d in blockflow.blocks()[:5]:
        _, text, _ = run_cli("blocks", d["type"])
        assert d["equations"].splitlines()[0] in text and d["summary"] in text


def test_solvers_are_the_programs():
    _, text, _ = run_cli("solvers")
    names = [s["name"] for s in blockflow.solvers()]
    assert {"ode45", "ode4", "cvode"} <= set(names)
    for name in names:
        assert name in text


def test_a_diagram_lists_its_blocks_ports_and_log():
    d = blockflow.load(FIG3)
    assert "plant" in d.blocks and "ctrl" in d.blocks
    assert d.ports["plant.angles"] == 3
    assert d.log == ["plant.angles", "ctrl.u", "observer.z", "wind.d"]


def test_graph_writes_the_programs_picture(tmp_path):
    d = blockflow.load(FIG3)
    mine, theirs = tmp_path / "py.dot", tmp_path / "cli.dot"
    d.graph(str(mine))
    run_cli("graph", FIG3, "--out", str(theirs))
    assert mine.read_text() == theirs.read_text() == d.dot()
    if shutil.which("dot"):
        svg = tmp_path / "fig3.svg"
        d.graph(str(svg))
        assert "<svg" in svg.read_text()
    # A file that cannot be written is an error, never "wrote".
    (tmp_path / "a_file").write_text("")
    with pytest.raises(blockflow.WriteError):
        d.graph(str(tmp_path / "a_file" / "fig3.dot"))


def test_the_version_is_the_projects():
    with open("CMakeLists.txt", encoding="utf-8") as f:
        declared = next(line for line in f if line.startswith("project(blockflow VERSION"))
    assert blockflow.__version__ == declared.split()[2]
    assert repr(blockflow.load(FIG3)).startswith("<blockflow.Diagram fig3_smc_leso")
