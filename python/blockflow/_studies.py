"""sweep() and tune(): the command line's studies from Python (docs/python.md)."""

import os as _os

import numpy as _np

from . import _blockflow as _core


def _spec_args(spec, kind):
    """(path, text) of a spec given as a file or as a dict. A dict's path is
    only the name of the files it writes: NAME.KIND.yaml from its name."""
    if isinstance(spec, dict):
        doc = dict(spec)
        doc.setdefault("file_format", 1)
        stem = "".join(c if c.isalnum() or c in "-_" else "_" for c in str(doc.get("name", kind)))
        return "%s.%s.yaml" % (stem or kind, kind), _core._to_yaml(doc, block_style=True)
    return _os.fspath(spec), None


def _path(p):
    return None if p is None else _os.fspath(p)


class SweepResult:
    """One row per run: `index`, `seed`, `values` (runs x parameters, named
    by `parameters`), `metric_values` (runs x metrics, named by `metrics`;
    NaN for a failed run), `ok` and `failure`. r["ctrl.k"] or r["rms_roll"]
    is one column."""

    def __init__(self, raw):
        self.parameters = list(raw["parameters"])
        self.metrics = list(raw["metrics"])
        self.index = raw["index"]
        self.seed = raw["seed"]
        self.values = raw["values"]
        self.metric_values = raw["metric_values"]
        self.ok = raw["ok"]
        self.failure = list(raw["failure"])
        self.planned = raw["planned"]
        self.seconds = raw["seconds"]
        self.interrupted = raw["interrupted"]
        self.save_failure = raw["save_failure"]

    def __len__(self):
        return len(self.index)

    def __getitem__(self, name):
        if name in self.metrics:
            return self.metric_values[:, self.metrics.index(name)]
        if name in self.parameters:
            return self.values[:, self.parameters.index(name)]
        raise KeyError("%r is neither a parameter (%s) nor a metric (%s)"
                       % (name, ", ".join(self.parameters), ", ".join(self.metrics)))

    def best(self, metric, minimize=True):
        """The run (its row index) with the least (or greatest) `metric`
        among those that ran."""
        column = self[metric]
        if not _np.any(self.ok):
            raise ValueError("every run failed")
        masked = _np.where(self.ok, column, _np.inf if minimize else -_np.inf)
        return int(_np.argmin(masked) if minimize else _np.argmax(masked))

    def best_parameters(self, metric, minimize=True):
        """The parameters of that run, {name: value}."""
        row = self.best(metric, minimize)
        return dict(zip(self.parameters, self.values[row]))

    def to_pandas(self):
        """One row per run: run, seed, the parameters, the metrics, ok, failure."""
        import pandas
        frame = pandas.DataFrame({"run": self.index, "seed": self.seed})
        for j, name in enumerate(self.parameters):
            frame[name] = self.values[:, j]
        for j, name in enumerate(self.metrics):
            frame[name] = self.metric_values[:, j]
        frame["ok"] = self.ok
        frame["failure"] = self.failure
        return frame

    def __repr__(self):
        return "<blockflow.SweepResult %d runs (%d failed), %d parameters, %d metrics>" % (
            len(self), int(_np.sum(~self.ok)), len(self.parameters), len(self.metrics))


def sweep(spec, threads=0, runs=None, out=None, save_runs=None, format="", progress=False, allow_plugins=False):
    """Runs a sweep, as `blockflow sweep SPEC`: `spec` is a sweep file or a
    dict of the same keys (its `diagram:` relative to the working
    directory). threads: 0 for every core; runs: "A:B"; out: the summary
    to write (.csv, .mat or .h5); save_runs: a directory for each run's log,
    in `format` (csv, mat, mat5, h5; default the summary's). Raises
    DiagramError for a bad spec; KeyboardInterrupt (with .result) on Ctrl-C."""
    path, text = _spec_args(spec, "sweep")
    try:
        raw = _core._sweep(path, text, threads, runs, _path(out), _path(save_runs), format, progress,
                           allow_plugins)
    except KeyboardInterrupt as e:
        if hasattr(e, "result"):
            e.result = SweepResult(e.result)
        raise
    return SweepResult(raw)


class TuneResult:
    """`best` ({parameter: value}), `best_cost`, `before` (the objective at
    the diagram's own values), `history` (cycles x [cycle, best, mean,
    evaluations]), `evaluations`, `failed_runs`, `written` (the files of
    out_dir)."""

    def __init__(self, raw):
        self.parameters = list(raw["parameters"])
        self.bounds = dict(zip(self.parameters, (tuple(b) for b in raw["bounds"])))
        self.initial = dict(zip(self.parameters, raw["initial"]))
        self.best = dict(zip(self.parameters, raw["best"]))
        self.best_cost = raw["best_cost"]
        self.before = raw["before"]
        self.kept_own_values = raw["kept_own_values"]
        self.evaluations = raw["evaluations"]
        self.failed_runs = raw["failed_runs"]
        self.history = raw["history"]
        self.seconds = raw["seconds"]
        self.threads = raw["threads"]
        self.interrupted = raw["interrupted"]
        self.warnings = list(raw["warnings"])
        self.nothing_found = raw["nothing_found"]
        self.written = list(raw.get("written", []))

    def __repr__(self):
        return "<blockflow.TuneResult %s: %.6g -> %.6g in %d evaluations>" % (
            self.best, self.before, self.best_cost, self.evaluations)


def tune(spec, threads=0, progress=False, out_dir=None, allow_plugins=False):
    """Tunes with the artificial bee colony, as `blockflow tune SPEC`: `spec`
    is a tune file or a dict of its keys. out_dir: write the overlay,
    history and plot there, as the command line does."""
    path, text = _spec_args(spec, "tune")
    try:
        raw = _core._tune(path, text, threads, progress, _path(out_dir), allow_plugins)
    except KeyboardInterrupt as e:
        if hasattr(e, "result"):
            e.result = TuneResult(e.result)
        raise
    return TuneResult(raw)


class TestReport:
    """What `blockflow test` reports: `results` (one dict per test file:
    file, name, passed, failure, input_error, expectations with kind,
    signal, passed, measured, bound and their place), `text` (what the
    command prints), `exit_code` (0 passed, 1 failed, 2 bad input) and
    `passed`."""

    def __init__(self, raw):
        self.results = list(raw["results"])
        self.files = raw["files"]
        self.exit_code = raw["exit_code"]
        self.text = raw["text"]
        self.errors = raw["errors"]
        self.interrupted = raw["interrupted"]

    @property
    def passed(self):
        return self.exit_code == 0

    def __bool__(self):
        return self.passed

    def __repr__(self):
        return "<blockflow.TestReport %d files, exit code %d>" % (self.files, self.exit_code)


def run_tests(*paths, allow_plugins=False, check=False):
    """Runs diagram test files (*.test.yaml; a directory: every one below
    it), as `blockflow test PATHS` does. With check=True, a failure raises
    AssertionError holding the command's report, for a pytest case:

        def test_diagrams():
            blockflow.run_tests("diagrams/tests", check=True)
    """
    if len(paths) == 1 and isinstance(paths[0], (list, tuple)):
        paths = tuple(paths[0])
    report = TestReport(_core._run_tests([_os.fspath(p) for p in paths], allow_plugins))
    if check and not report.passed:
        raise AssertionError("diagram tests failed (exit code %d):\n%s%s"
                             % (report.exit_code, report.text, report.errors))
    return report
