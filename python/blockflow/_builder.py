"""Building a diagram in code (docs/python.md).

The Builder writes the diagram as the YAML a person would (docs/format.md)
and loads it with the loader, so a built diagram gets every check a file
gets, and to_yaml() gives the file that reproduces it.
"""

import itertools as _itertools

from . import _blockflow as _core

_counter = _itertools.count(1)


class Builder:
    """b = Builder("servo", t_end=5, solver="ode45")
    b.add("plant", "state_space", A=[[0, 1], [-2, -3]], B=[[0], [1]], C=[[1, 0]], D=[[0]])
    b.add("ctrl", "gain", k=2)
    b.connect("plant.y", "ctrl.u")
    d = b.build()"""

    def __init__(self, name="diagram", description=None, t_end=None, log_dt=None, solver=None):
        self._name = name
        self._description = description
        self._t_end = t_end
        self._log_dt = log_dt
        # solver="ode45" is {type: ode45}; a dict gives options too.
        self._solver = {"type": solver} if isinstance(solver, str) else solver
        self._parameters = {}
        self._blocks = {}
        self._connections = []
        self._log = []
        self._functions = []  # python_function callables registered by this builder

    def parameter(self, name, value):
        """A diagram parameter, which block parameters use as "= name"."""
        self._parameters[name] = value
        return self

    def add(self, id, type, **params):
        """Adds block `id` of `type` with its parameters (numbers, lists,
        NumPy arrays, str such as "57 deg" or "= 2 * Kp"). A python_function's
        `function` may be the callable itself."""
        if id in self._blocks:
            raise ValueError("block '%s' is added twice" % id)
        fn = params.get("function")
        if type == "python_function" and callable(fn):
            name = "builder%d:%s" % (next(_counter), id)
            _core.register_function(name, fn)
            self._functions.append(name)
            params["function"] = name
        block = {"type": type}
        block.update(params)
        self._blocks[id] = block
        return self

    def connect(self, source, destination):
        """Wires output `source` ("plant.y") to input `destination` ("ctrl.u")."""
        self._connections.append("%s -> %s" % (source, destination))
        return self

    def log(self, *signals):
        """Logs these outputs ("plant.y"); by default, none."""
        self._log.extend(signals)
        return self

    def _document(self):
        doc = {"file_format": 1, "name": self._name}
        if self._description is not None:
            doc["description"] = self._description
        for key, value in (("t_end", self._t_end), ("log_dt", self._log_dt), ("solver", self._solver)):
            if value is not None:
                doc[key] = value
        if self._parameters:
            doc["parameters"] = self._parameters
        doc["blocks"] = self._blocks
        if self._connections:
            doc["connections"] = self._connections
        if self._log:
            doc["log"] = self._log
        return doc

    def to_yaml(self, path=None):
        """The diagram as YAML (docs/format.md); with `path`, also written there."""
        text = _core._to_yaml(self._document(), block_style=True)
        if not text.endswith("\n"):
            text += "\n"
        if path is not None:
            import os
            with open(os.fspath(path), "w", encoding="utf-8") as f:
                f.write(text)
        return text

    def build(self, set=None, params=None, t_end=None):
        """The checked Diagram; raises DiagramError as load() does (the
        places it cites are lines of to_yaml()'s text)."""
        return _core._load("<builder %s>" % self._name, set=set, params=params, t_end=t_end,
                           text=self.to_yaml())
