"""Public API: every argument documented (NumPy style), unknown keywords refused.

After python-control's ``docstrings_test.py`` and ``kwargs_test.py``: every function exported in
``upsetlab.__all__`` and in the subpackages' ``__all__`` has a ``Parameters`` section naming
each of its arguments (``a, b`` on one line counts for both), and every public function that
takes ``**kwargs`` refuses an unknown keyword with an error naming it.
"""

from __future__ import annotations

import importlib
import inspect
import re

import pytest

import upsetlab

PACKAGES = ("upsetlab", "upsetlab.model", "upsetlab.analysis", "upsetlab.sim",
            "upsetlab.continuation", "upsetlab.bifurcation", "upsetlab.ident",
            "upsetlab.reference", "upsetlab.viz", "upsetlab.store")  # fmt: skip

# continuation/ belongs to another work package this round; its gaps are tracked here so the
# test flips to a failure (strict xfail) once they are fixed
KNOWN_GAPS: set[str] = set()

SECTIONS = ("Returns", "Raises", "Yields", "Attributes", "Notes", "Examples", "See Also",
            "Warns", "Warnings", "Other Parameters", "References")  # fmt: skip


def _public_functions():
    seen: dict[int, tuple[str, object]] = {}
    for pkg in PACKAGES:
        mod = importlib.import_module(pkg)
        for name in getattr(mod, "__all__", ()):
            obj = getattr(mod, name)
            if inspect.isfunction(obj) and id(obj) not in seen:
                seen[id(obj)] = (f"{obj.__module__}.{obj.__qualname__}", obj)
    return sorted(seen.values(), key=lambda t: t[0])


FUNCTIONS = _public_functions()


def documented_parameters(doc: str) -> set[str] | None:
    """Names in the ``Parameters`` section of a NumPy docstring (None: no such section)."""
    lines = inspect.cleandoc(doc).splitlines()
    for i, line in enumerate(lines[:-1]):
        if line.strip() == "Parameters" and re.fullmatch(r"-{3,}", lines[i + 1].strip()):
            break
    else:
        return None
    body = []
    for j in range(i + 2, len(lines)):
        if lines[j].strip() in SECTIONS and j + 1 < len(lines) and lines[j + 1].startswith("---"):
            break
        body.append(lines[j])
    indent = min((len(x) - len(x.lstrip()) for x in body if x.strip()), default=0)
    names: set[str] = set()
    for x in body:
        if x.strip() and len(x) - len(x.lstrip()) == indent:
            head = x.strip().split(" : ")[0]
            names |= {n.strip().lstrip("*") for n in head.split(",") if n.strip()}
    return names


def test_there_is_a_public_api_to_check():
    names = {n for n, _ in FUNCTIONS}
    # the main entry points are among them (and the lazy top level resolves them)
    for fn in ("simulate", "trim", "continue_trim", "mof", "load_model", "simulate_batch"):
        assert any(n.endswith("." + fn) for n in names), fn
    assert len(FUNCTIONS) > 40
    assert upsetlab.simulate is importlib.import_module("upsetlab.sim").simulate


@pytest.mark.parametrize(("qualname", "fn"), FUNCTIONS, ids=[n for n, _ in FUNCTIONS])
def test_every_argument_is_documented(qualname, fn, request):
    if qualname in KNOWN_GAPS:
        request.applymarker(pytest.mark.xfail(strict=True, reason="continuation/ is elsewhere"))
    sig = inspect.signature(fn)
    args = [p.name for p in sig.parameters.values()
            if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]  # fmt: skip
    doc = inspect.getdoc(fn) or ""
    assert doc.strip(), f"{qualname} has no docstring"
    if not args:
        return
    names = documented_parameters(doc)
    assert names is not None, f"{qualname}: no 'Parameters' section for {args}"
    missing = [a for a in args if a not in names]
    assert not missing, f"{qualname}: arguments not documented: {missing}"


def test_the_parser_sees_a_missing_argument():
    def f(a, b, c=1):
        """Doc.

        Parameters
        ----------
        a, b
            Numbers.

        Returns
        -------
        c
            Not a parameter.
        """

    assert documented_parameters(f.__doc__) == {"a", "b"}


# -- unknown keywords -----------------------------------------------------------------------------
def _kwargs_calls(tmp_path):
    """One call per public **kwargs function, with an unknown keyword ``bogus_option``."""
    import numpy as np

    from upsetlab.analysis import climb, level, sideslip, turn
    from upsetlab.analysis.lpv import trim_sequence
    from upsetlab.catalog import load_model
    from upsetlab.ident import mof_blended
    from upsetlab.ident.data import load_data
    from upsetlab.ident.mof import identify_from_csv

    csv = tmp_path / "d.csv"
    rng = np.random.default_rng(0)
    a = rng.uniform(-0.2, 0.4, 200)
    csv.write_text("a,z\n" + "\n".join(f"{x},{1 + x * x}" for x in a))
    x = {"alpha": a, "beta": rng.uniform(-0.1, 0.1, 200)}
    return {
        "upsetlab.analysis.motions.level": lambda: level(100.0, bogus_option=1),
        "upsetlab.analysis.motions.climb": lambda: climb(100.0, 0.05, bogus_option=1),
        "upsetlab.analysis.motions.turn": lambda: turn(100.0, 0.1, bogus_option=1),
        "upsetlab.analysis.motions.sideslip": lambda: sideslip(100.0, 0.05, bogus_option=1),
        "upsetlab.analysis.lpv.trim_sequence": lambda: trim_sequence(
            load_model("gtm"), [level(100.0)], bogus_option=1
        ),
        "upsetlab.ident.data.load_data": lambda: load_data(csv, bogus_option=1),
        "upsetlab.ident.mof.identify_from_csv": lambda: identify_from_csv(
            csv, "z", ["a"], 2, bogus_option=1
        ),
        "upsetlab.ident.blended.mof_blended": lambda: mof_blended(
            x, 1 + x["alpha"] ** 2, ["alpha", "beta"], 2, [0.0, 0.2], bogus_option=1
        ),
    }


def test_every_kwargs_function_refuses_unknown_keywords(tmp_path):
    from upsetlab.errors import UpsetlabError

    calls = _kwargs_calls(tmp_path)
    varkw = {
        n
        for n, fn in FUNCTIONS
        if any(p.kind == p.VAR_KEYWORD for p in inspect.signature(fn).parameters.values())
    }
    assert varkw <= set(calls), f"no unknown-keyword check for {sorted(varkw - set(calls))}"
    for name in sorted(varkw):
        with pytest.raises((TypeError, UpsetlabError)) as err:
            calls[name]()
        assert "bogus_option" in str(err.value), (name, str(err.value))
