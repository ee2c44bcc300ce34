"""The public solver API: every re-exported name resolves, and every public function's docstring says
what each of its arguments is (``solvers/__init__.py``)."""

from __future__ import annotations

import inspect

import pytest

import solvers
import solvers.transient as transient


def _public():
    for module, names in ((solvers, solvers.__all__), (transient, transient.__all__)):
        for name in names:
            yield f"{module.__name__}.{name}", getattr(module, name)


@pytest.mark.parametrize("name,obj", list(_public()), ids=[n for n, _ in _public()])
def test_public_names_say_what_they_take(name, obj):
    if not callable(obj):
        return
    doc = inspect.getdoc(obj) or ""
    assert doc.strip(), f"{name} has no docstring"
    target = getattr(obj, "py_func", obj)  # a compiled function's Python source
    if inspect.isclass(target):
        return  # dataclasses and named tuples describe their fields in the class docstring
    params = [p for p in inspect.signature(target).parameters if p not in ("self", "kw", "kwargs")]
    missing = [p for p in params if p not in doc]
    assert not missing, f"{name}: the docstring does not mention {missing}"
