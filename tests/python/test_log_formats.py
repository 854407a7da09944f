"""`blockflow run --out` in MAT and HDF5, read the way a Python user reads
them (scipy.io.loadmat for MAT v5, h5py for MAT v7.3 and HDF5), against the
CSV parsed with float(): the same numbers, bit for bit (docs/outputs.md).

ctest runs this with /usr/bin/python3 -m pytest and sets BLOCKFLOW_CLI (the
program) and BLOCKFLOW_SOURCE_DIR (the source tree).
"""
import os
import subprocess

import pytest

np = pytest.importorskip("numpy")

CLI = os.environ.get("BLOCKFLOW_CLI", os.environ.get("BLOCKFLOW_EXE", ""))
SOURCE = os.environ.get("BLOCKFLOW_SOURCE_DIR", "")
FIG3 = os.path.join(SOURCE, "diagrams", "fig3_smc_leso.yaml")
FAILING = os.path.join(SOURCE, "tests", "failing_runs", "diverging_servo.yaml")

pytestmark = pytest.mark.skipif(not os.path.exists(CLI), reason="BLOCKFLOW_CLI is not set to the blockflow program")


def run(diagram, out, *extra):
    """Runs `blockflow run DIAGRAM --out OUT`; its exit code."""
    return subprocess.run([CLI, "run", diagram, "--out", str(out), "--quiet", *extra],
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode


def read_csv(path):
    """The columns (after t), t, the values (rows x columns) and the
    '# stopped:' reason of a CSV log, numbers parsed with float()."""
    columns, rows, stopped = None, [], ""
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("# stopped: "):
                stopped = line[len("# stopped: "):]
            if not line or line.startswith("#"):
                continue
            fields = line.split(",")
            if columns is None:
                columns = fields[1:]
                continue
            rows.append([float(x) for x in fields])
    table = np.array(rows, dtype=np.float64)
    return columns, table[:, 0], table[:, 1:], stopped


def signals(columns):
    """{"plant.angles": [column indices]} in order."""
    out = {}
    for i, c in enumerate(columns):
        out.setdefault(c[:c.rindex("[")], []).append(i)
    return out


def same_bits(a, b):
    a = np.ascontiguousarray(a, dtype=np.float64)
    b = np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def mat73_text(dataset):
    """A MATLAB char array of a v7.3 file (UTF-16 code units) as str."""
    units = np.asarray(dataset[()]).astype(np.uint16).flatten(order="F")
    if dataset.attrs.get("MATLAB_empty", 0):
        return ""
    return units.tobytes().decode("utf-16-le")


def check_h5(path, columns, t, values):
    h5py = pytest.importorskip("h5py")
    with h5py.File(path, "r") as f:
        assert same_bits(f["t"][()], t)
        for name, cols in signals(columns).items():
            assert same_bits(f[name][()], values[:, cols]), name
            assert f[name].attrs["name"] == name


def check_mat5(path, columns, t, values):
    sio = pytest.importorskip("scipy.io")
    m = sio.loadmat(str(path))
    for name, cols in signals(columns).items():
        s = m[name.replace(".", "_")][0, 0]
        assert same_bits(s["time"][:, 0], t), name
        assert same_bits(s["values"], values[:, cols]), name
        assert s["name"][0] == name
    return m


def check_mat73(path, columns, t, values):
    h5py = pytest.importorskip("h5py")
    with h5py.File(path, "r") as f:
        for name, cols in signals(columns).items():
            g = f[name.replace(".", "_")]
            # HDF5 keeps MATLAB's column-major N x width as width x N.
            assert same_bits(g["time"][()].T[:, 0], t), name
            assert same_bits(g["values"][()].T, values[:, cols]), name
            assert mat73_text(g["name"]) == name


def test_a_run_reads_back_the_same_in_every_format(tmp_path):
    assert run(FIG3, tmp_path / "run.csv") == 0
    assert run(FIG3, tmp_path / "run.h5") == 0
    assert run(FIG3, tmp_path / "run.mat") == 0
    assert run(FIG3, tmp_path / "run5.mat", "--format", "mat5") == 0
    columns, t, values, stopped = read_csv(tmp_path / "run.csv")
    assert stopped == "" and len(t) > 100
    check_h5(tmp_path / "run.h5", columns, t, values)
    check_mat73(tmp_path / "run.mat", columns, t, values)
    m = check_mat5(tmp_path / "run5.mat", columns, t, values)
    assert m["blockflow_run"][0, 0]["file"][0] == FIG3


def test_a_failed_run_keeps_every_row_and_the_reason(tmp_path):
    assert run(FAILING, tmp_path / "run.csv") == 1
    assert run(FAILING, tmp_path / "run.h5") == 1
    assert run(FAILING, tmp_path / "run.mat") == 1
    assert run(FAILING, tmp_path / "run5.mat", "--format", "mat5") == 1
    columns, t, values, stopped = read_csv(tmp_path / "run.csv")
    assert "simulation failed at t = " in stopped
    check_h5(tmp_path / "run.h5", columns, t, values)
    check_mat73(tmp_path / "run.mat", columns, t, values)
    m = check_mat5(tmp_path / "run5.mat", columns, t, values)
    assert m["blockflow_run"][0, 0]["stopped"][0] == stopped
    h5py = pytest.importorskip("h5py")
    with h5py.File(tmp_path / "run.h5", "r") as f:
        assert f.attrs["stopped"] == stopped
    with h5py.File(tmp_path / "run.mat", "r") as f:
        assert mat73_text(f["blockflow_run"]["stopped"]) == stopped
    assert sorted(os.listdir(tmp_path)) == ["run.csv", "run.h5", "run.mat", "run5.mat"]


def test_an_unknown_format_is_bad_input(tmp_path):
    assert run(FIG3, tmp_path / "run.xlsx") == 2
    assert run(FIG3, tmp_path / "run.csv", "--format", "parquet") == 2
    assert os.listdir(tmp_path) == []


LONG_RUN = os.path.join(SOURCE, "tests", "cli", "long_run.yaml")


@pytest.mark.parametrize("name,extra", [("run.h5", []), ("run.mat", ["--format", "mat5"])])
def test_ctrl_c_leaves_a_whole_file_that_says_so(tmp_path, name, extra):
    import re
    import signal
    import time
    out = tmp_path / name
    p = subprocess.Popen([CLI, "run", LONG_RUN, "--out", str(out), "--quiet", *extra],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    # The temporary file beside the target shows the run is under way.
    for _ in range(200):
        if any(f.startswith("." + name + ".tmp-") for f in os.listdir(tmp_path)):
            break
        time.sleep(0.05)
    time.sleep(0.5)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert os.listdir(tmp_path) == [name]  # the temporary file was renamed
    if name.endswith(".h5"):
        h5py = pytest.importorskip("h5py")
        with h5py.File(out, "r") as f:
            stopped, t = f.attrs["stopped"], f["t"][()]
            assert f["hold.y"].shape == (len(t), 1)
    else:
        sio = pytest.importorskip("scipy.io")
        m = sio.loadmat(str(out))
        stopped = m["blockflow_run"][0, 0]["stopped"][0]
        t = m["hold_y"][0, 0]["time"][:, 0]
    said = re.fullmatch(r"interrupted by SIGINT at t = ([0-9.e+-]+) s", stopped)
    assert said, stopped
    assert len(t) > 10
    assert abs(t[-1] - float(said.group(1))) < 1e-9


def test_a_sweep_summary_reads_back_with_scipy_and_h5py(tmp_path):
    sio = pytest.importorskip("scipy.io")
    h5py = pytest.importorskip("h5py")
    sweep = os.path.join(SOURCE, "tests", "data", "study", "grid.sweep.yaml")
    for out, extra in [("s.csv", []), ("s5.mat", ["--format", "mat5"]), ("s.h5", [])]:
        code = subprocess.run([CLI, "sweep", sweep, "--out", str(tmp_path / out), "-q", *extra],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode
        assert code == 0, out
    with open(tmp_path / "s.csv") as f:
        header = f.readline().rstrip("\n").split(",")
        rows = [line.rstrip("\n").split(",") for line in f if not line.startswith("#")]
    m = sio.loadmat(str(tmp_path / "s5.mat"))
    with h5py.File(tmp_path / "s.h5", "r") as h5:
        for c, name in enumerate(header[:-1]):  # the last is the status
            want = np.array([float(r[c]) for r in rows])
            assert same_bits(m[name.replace(".", "_")][:, 0], want), name
            assert same_bits(h5[name][()], want), name
        assert [s.decode() for s in h5["status"][()]] == [r[-1].strip('"') for r in rows]
    assert [s[0] for s in m["status"][:, 0]] == [r[-1].strip('"') for r in rows]
