"""The Python of docs/python.md and README.md runs as written: each page's
```python blocks, in order, in one namespace, from a directory that holds
the repository's files (links), as a reader runs them."""

import os
import re

import pytest

from conftest import source


def python_blocks(page):
    with open(source(page), encoding="utf-8") as f:
        text = f.read()
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


@pytest.mark.parametrize("page", ["docs/python.md", "README.md"])
def test_the_pages_python_runs(tmp_path, monkeypatch, page):
    blocks = python_blocks(page)
    assert blocks, page + " has no ```python block"
    for name in ("diagrams", "examples", "tests"):
        os.symlink(source(name), tmp_path / name)
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for code in blocks:
        exec(compile(code, page, "exec"), namespace)
    # What the blocks leave behind is what they say.
    if "r" in namespace and hasattr(namespace["r"], "stop_reason"):
        assert namespace["r"].stop_reason == "t_end"
