"""blockflow: Simulink-style block diagrams, run by a C++ engine (docs/python.md).

    import blockflow
    d = blockflow.load("diagrams/fig3_smc_leso.yaml", set={"ctrl.k": 4})
    r = d.run(t_end=10, solver="ode45")
    r.t, r["plant.angles"]          # NumPy arrays: (samples,), (samples, 3)

Everything runs in the engine, with the GIL released; the results are the
command line's, bit for bit.
"""

import os as _os

from ._errors import DiagramError, Problem, SimulationError, WriteError
from . import _blockflow as _core
from ._blockflow import __version__
from ._blockflow import (Diagram, Result, blocks, register_function, registered_functions, solvers,
                         unregister_function)
from ._builder import Builder
from ._studies import SweepResult, TestReport, TuneResult, run_tests, sweep, tune

__all__ = [
    "load", "Diagram", "Result", "Builder", "sweep", "tune", "SweepResult", "TuneResult", "run_tests",
    "TestReport", "blocks",
    "solvers", "register_function", "unregister_function", "registered_functions", "DiagramError",
    "SimulationError", "WriteError", "Problem",
]


def load(path, set=None, params=None, t_end=None, log=None, allow_plugins=False):
    """Loads and checks a diagram, as `blockflow run` does.

    set: {"ctrl.k": 4, "plant.initial_angles": "[10 deg, 0, 0]"} or a list of
        "name=value" texts (--set); a str value is YAML text, as on the
        command line.
    params: overlay files (--params), applied in order.
    t_end: the final time, s (--t-end).
    log: the signals to log in place of the diagram's (--log).
    allow_plugins: load the plugins the diagram names (their code runs).

    Raises DiagramError, whose .errors lists every problem found.
    """
    return _core._load(path, set=set, params=params, t_end=t_end, log=log, allow_plugins=allow_plugins)


def _to_pandas(self):
    """The log as a pandas DataFrame indexed by t, a column per channel
    (a copy). Needs pandas."""
    try:
        import pandas
    except ImportError as e:  # pragma: no cover - depends on the machine
        raise ImportError("Result.to_pandas() needs pandas (Debian: python3-pandas)") from e
    return pandas.DataFrame(self.values.copy(), index=pandas.Index(self.t.copy(), name="t"),
                            columns=list(self.columns))


def _diagram_to_yaml(self, path=None):
    """The diagram as YAML: a built diagram's text, or a loaded file's own
    text. With `path`, also writes it there. A file loaded with set=,
    params=, t_end= or log= is not its file any more: ValueError."""
    text = self.yaml_text
    if self.overridden:
        raise ValueError("%s was loaded with set=, params=, t_end= or log=: its file is not what runs; "
                         "save the file and its overrides, or build the diagram with a Builder" % self.file)
    if not text:
        with open(self.file, encoding="utf-8") as f:
            text = f.read()
    if path is not None:
        with open(_os.fspath(path), "w", encoding="utf-8") as f:
            f.write(text)
    return text


Result.to_pandas = _to_pandas
Diagram.to_yaml = _diagram_to_yaml
