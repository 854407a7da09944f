"""python_function: a block whose output is a Python callable's
(docs/python.md)."""

import math

import numpy as np
import pytest

import blockflow


def sampled(function, ts=0.1, t_end=1.0, output_width=1):
    b = blockflow.Builder("pyfn", t_end=t_end, solver="ode4")
    b.add("wave", "sine", amplitude=2, frequency=1)
    b.add("law", "python_function", function=function, sample_time=ts, output_width=output_width)
    b.add("x", "integrator")
    b.connect("wave.y", "law.u").connect("law.y", "x.u")
    b.log("law.y", "wave.y")
    return b


def test_the_function_is_called_at_each_hit_with_t_and_the_input():
    calls = []

    def law(t, u):
        calls.append((t, u.copy()))
        return 3 * u[0] - t

    r = sampled(law).build().run()
    y = r["law.y"][:, 0]
    hits = np.round(r.t / 0.1) * 0.1
    # At each hit y = 3 u(t_k) - t_k with u = 2 sin(2 pi t) (frequency 1 Hz).
    expected = 3 * 2 * np.sin(2 * np.pi * hits) - hits
    assert np.max(np.abs(y - expected)) < 1e-12
    times = [c[0] for c in calls]
    assert times == sorted(times) and abs(times[-1] - 1.0) < 1e-12
    assert all(isinstance(c[1], np.ndarray) and c[1].shape == (1,) for c in calls)


def test_a_registered_name_serves_a_file_diagram(tmp_path):
    blockflow.register_function("double_it", lambda t, u: 2 * u)
    b = blockflow.Builder("named", t_end=0.5, solver="ode4")
    b.add("wave", "sine", amplitude=1, frequency=2)
    b.add("law", "python_function", function="double_it", sample_time=0.05)
    b.add("x", "integrator")
    b.connect("wave.y", "law.u").connect("law.y", "x.u")
    b.log("law.y", "wave.y")
    path = tmp_path / "named.yaml"
    b.to_yaml(path)
    r = blockflow.load(str(path)).run()
    assert "double_it" in blockflow.registered_functions()
    k = np.isclose(np.round(r.t / 0.05) * 0.05, r.t, atol=1e-12)
    assert np.array_equal(r["law.y"][k, 0], 2 * r["wave.y"][k, 0])
    assert blockflow.unregister_function("double_it")
    with pytest.raises(blockflow.DiagramError, match="no Python function 'double_it'"):
        blockflow.load(str(path))


def test_an_exception_in_the_function_fails_the_run_at_its_time_in_its_block():
    def law(t, u):
        if t > 0.45:
            raise ZeroDivisionError("boom")
        return 0.0

    with pytest.raises(blockflow.SimulationError) as info:
        sampled(law).build().run()
    e = info.value
    assert e.block == "law"
    assert abs(e.time - 0.5) < 1e-12
    assert "ZeroDivisionError" in str(e) and "boom" in str(e)
    assert e.result.t[-1] <= 0.5 and len(e.result) > 0


@pytest.mark.parametrize("returned, problem", [([1.0, 2.0], "2 values"), ("x", "not numbers"),
                                               (math.nan, "not finite")])
def test_a_wrong_result_fails_the_run(returned, problem):
    with pytest.raises(blockflow.SimulationError, match=problem):
        sampled(lambda t, u: returned).build().run()


def test_it_must_be_discrete():
    b = blockflow.Builder("continuous", t_end=1)
    b.add("wave", "sine")
    b.add("law", "python_function", function=lambda t, u: u, sample_time="continuous")
    b.connect("wave.y", "law.u")
    with pytest.raises(blockflow.DiagramError, match="sample period"):
        b.build()


def test_studies_with_threads_call_it_safely(tmp_path):
    # A sweep's threads take the GIL in turn for each call: no deadlock, and
    # the same results whatever the number of threads.
    blockflow.register_function("gain_law", lambda t, u: 1.5 * u)
    b = blockflow.Builder("swept", t_end=0.5, solver="ode4")
    b.add("wave", "sine", amplitude=1, frequency=1)
    b.add("law", "python_function", function="gain_law", sample_time=0.01)
    b.add("scale", "gain", k=1)
    b.add("x", "integrator")
    b.connect("wave.y", "law.u").connect("law.y", "scale.u").connect("scale.y", "x.u")
    b.log("x.y")
    b.to_yaml(tmp_path / "swept.yaml")
    spec = {"diagram": str(tmp_path / "swept.yaml"), "grid": {"scale.k": [1, 2, 3, 4]},
            "metrics": [{"name": "x_end", "final": "x.y"}]}
    one = blockflow.sweep(spec, threads=1)
    two = blockflow.sweep(spec, threads=2)
    assert np.array_equal(one["x_end"], two["x_end"])
    # x(T) = k * 1.5 * integral of the held sine: proportional to k.
    assert np.allclose(one["x_end"] / one["scale.k"], one["x_end"][0], rtol=1e-12)


def test_it_is_a_sampled_block_like_any_other():
    # 2 u at 1 ms in Python is gain + zoh in C++: the same run, bit for bit.
    def diagram(law):
        b = blockflow.Builder("same", t_end=1, solver="ode4")
        b.add("w", "sine", frequency=3)
        b.add("x", "integrator")
        if law:
            b.add("law", "python_function", function=lambda t, u: 2 * u[0], sample_time=1e-3)
            b.connect("w.y", "law.u").connect("law.y", "x.u")
        else:
            b.add("k", "gain", k=2)
            b.add("hold", "zoh", sample_time=1e-3)
            b.connect("w.y", "k.u").connect("k.y", "hold.u").connect("hold.y", "x.u")
        b.log("x.y")
        return b.build().run()
    assert np.array_equal(diagram(True)["x.y"], diagram(False)["x.y"])
    assert np.array_equal(diagram(True).t, diagram(False).t)
