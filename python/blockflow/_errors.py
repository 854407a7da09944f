"""The exceptions of blockflow (docs/python.md)."""


class Problem:
    """One problem of a diagram, a study or an overlay, as the command line
    prints it: its kind ('unknown-parameter', ...), where (file, line and
    column, 1-based; 0 when not known) and what is wrong."""

    __slots__ = ("kind", "file", "line", "column", "message", "text")

    def __init__(self, kind, file, line, column, message, text):
        self.kind = kind
        self.file = file
        self.line = line
        self.column = column
        self.message = message
        self.text = text

    def __str__(self):
        return self.text

    def __repr__(self):
        return "Problem(%r, %r, %d, %d, %r)" % (self.kind, self.file, self.line, self.column, self.message)


class DiagramError(ValueError):
    """A diagram, overlay or study file that cannot be used. `errors` holds
    every Problem found (the loader reports them all at once)."""

    def __init__(self, message, errors=()):
        super().__init__(message)
        self.errors = list(errors)


class SimulationError(RuntimeError):
    """A run that failed: at simulated time `time`, in block `block` ('' when
    none can be blamed), because of `reason`. `result` holds the rows logged
    up to the failure (a Result), or None."""

    def __init__(self, message, time=float("nan"), block="", reason="", result=None):
        super().__init__(message)
        self.time = time
        self.block = block
        self.reason = reason
        self.result = result


class WriteError(OSError):
    """A file that could not be written (`path`); nothing claims it was."""

    def __init__(self, message, path=""):
        super().__init__(message)
        self.path = path
