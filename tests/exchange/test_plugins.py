"""Plug-ins through entry points: the example plug-in and a broken one.

The example package (``examples/upsetlab-example-plugin``) is "installed" the way an installer
lays it out: its package copied into a temporary site directory with a ``.dist-info`` whose
``entry_points.txt`` is generated from the package's own ``pyproject.toml``. Python's
``importlib.metadata`` discovers it from ``sys.path`` / ``PYTHONPATH`` exactly as for a pip
install (pip itself cannot build wheels offline here: no ``wheel`` package).
"""

from __future__ import annotations

import importlib
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "upsetlab-example-plugin"


def install_dist(site: Path, name: str, version: str, entry_points: dict, package: Path | None,
                 module_text: dict[str, str] | None = None) -> None:  # fmt: skip
    """Lay out a distribution in ``site``: package files plus ``<name>-<v>.dist-info``."""
    site.mkdir(parents=True, exist_ok=True)
    if package is not None:
        shutil.copytree(package, site / package.name)
    for mod, text in (module_text or {}).items():
        (site / f"{mod}.py").write_text(text)
    info = site / f"{name.replace('-', '_')}-{version}.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: {version}\n")
    lines = []
    for group, eps in entry_points.items():
        lines.append(f"[{group}]")
        lines += [f"{k} = {v}" for k, v in eps.items()]
        lines.append("")
    (info / "entry_points.txt").write_text("\n".join(lines))


@pytest.fixture(scope="module")
def example_site(tmp_path_factory):
    site = tmp_path_factory.mktemp("site_example")
    meta = tomllib.loads((EXAMPLE / "pyproject.toml").read_text())["project"]
    install_dist(site, meta["name"], meta["version"], meta["entry-points"],
                 EXAMPLE / "src" / "upsetlab_example_plugin")  # fmt: skip
    return site


@pytest.fixture(scope="module")
def broken_site(tmp_path_factory):
    site = tmp_path_factory.mktemp("site_broken")
    install_dist(
        site,
        "upsetlab-broken-plugin",
        "0.1",
        {
            "upsetlab.cli": {"broken": "upsetlab_broken_plugin:register"},
            "upsetlab.aero_components": {"brokenkind": "upsetlab_broken_plugin:Kind"},
        },
        None,
        {"upsetlab_broken_plugin": "raise RuntimeError('deliberately broken')\n"},
    )
    return site  # fmt: skip


def run_cli(args, *sites):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT / "src"), *map(str, sites)])
    env["COLUMNS"] = "200"
    return subprocess.run([sys.executable, "-m", "upsetlab.cli", *args], capture_output=True,
                          text=True, env=env, timeout=300)  # fmt: skip


@pytest.fixture
def on_path(request):
    """Put sites on sys.path for in-process discovery; undo, unregistering added kinds."""
    added = []

    def add(site):
        sys.path.insert(0, str(site))
        importlib.invalidate_caches()
        added.append(str(site))

    yield add
    from upsetlab import plugins
    from upsetlab.model.aero import COMPONENT_KINDS
    from upsetlab.model.spec import unregister_component_kind

    for kind in ("sigmoid",):
        if kind in COMPONENT_KINDS:
            unregister_component_kind(kind)
    for s in added:
        sys.path.remove(s)
    for mod in [m for m in sys.modules if m.startswith("upsetlab_example_plugin")]:
        del sys.modules[mod]
    importlib.invalidate_caches()
    plugins._reset()


def test_example_plugin_is_discovered_without_import(example_site, on_path):
    from upsetlab import plugins

    on_path(example_site)
    found = {(p.group, p.name) for p in plugins.discover()}
    assert ("upsetlab.aero_components", "sigmoid") in found
    assert ("upsetlab.cli", "example") in found
    assert "upsetlab_example_plugin.aero" not in sys.modules  # discovery imports nothing


def test_plugin_kind_used_in_a_spec(example_site, on_path):
    from upsetlab.catalog import load_spec
    from upsetlab.model.compiled import compile_model
    from upsetlab.model.spec import AircraftSpec

    on_path(example_site)
    data = load_spec("f16").to_dict()
    sig = {"kind": "sigmoid", "input": "alpha", "center": np.radians(20.0),
           "width": np.radians(2.0), "amplitude": 0.4}  # fmt: skip
    data["aerodynamics"]["coefficients"]["CZ"].append(sig)
    spec = AircraftSpec.from_dict(data)
    assert spec.aerodynamics.coefficients["CZ"][-1].kind == "sigmoid"
    base = compile_model(load_spec("f16")).steady
    with_sig = compile_model(spec).steady
    for alpha in (0.1, np.radians(20.0), 0.5):
        x = np.array([0, alpha, 0, 0, 0, 0, 600 * np.cos(alpha), 0, 600 * np.sin(alpha)])
        u = np.zeros(base.nu)
        d = with_sig.outputs_of(x, u)["CZ"] - base.outputs_of(x, u)["CZ"]
        expect = 0.4 / (1 + np.exp(-(alpha - np.radians(20.0)) / np.radians(2.0)))
        assert d == pytest.approx(expect, rel=1e-12, abs=1e-15)


def test_example_command_in_help_and_on_a_spec(example_site, tmp_path):
    help_run = run_cli(["--help"], example_site)
    assert help_run.returncode == 0, help_run.stderr
    assert "example-kinds" in help_run.stdout and help_run.stderr == ""
    import yaml

    from upsetlab.catalog import load_spec

    data = load_spec("f16").to_dict()
    data["aerodynamics"]["coefficients"]["CZ"].append(
        {"kind": "sigmoid", "input": "alpha", "center": 0.35, "width": 0.03, "amplitude": 0.4}
    )
    spec = tmp_path / "s.yaml"
    spec.write_text(yaml.safe_dump(data, sort_keys=False))
    run = run_cli(["example-kinds", str(spec)], example_site)
    assert run.returncode == 0, run.stderr
    assert "sigmoid" in run.stdout


def test_broken_plugin_gives_one_warning_line(broken_site):
    run = run_cli(["models", "list", "--json"], broken_site)
    assert run.returncode == 0
    lines = run.stderr.strip().splitlines()
    assert lines == ["warning: plug-in broken failed to load: RuntimeError: deliberately broken"]
    assert '"gtm"' in run.stdout  # the rest works
    help_run = run_cli(["--help"], broken_site)
    assert help_run.returncode == 0 and "trim" in help_run.stdout
    assert len(help_run.stderr.strip().splitlines()) == 1


def test_broken_aero_kind_warns_and_the_spec_error_is_clear(broken_site, on_path):
    import warnings

    from upsetlab.catalog import load_spec
    from upsetlab.errors import ModelDefinitionError, UpsetlabWarning
    from upsetlab.model.spec import AircraftSpec

    on_path(broken_site)
    data = load_spec("f16").to_dict()
    data["aerodynamics"]["coefficients"]["CZ"].append({"kind": "brokenkind"})
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with pytest.raises(ModelDefinitionError, match="brokenkind"):
            AircraftSpec.from_dict(data)
    msgs = [str(w.message) for w in caught if issubclass(w.category, UpsetlabWarning)]
    assert msgs == ["plug-in brokenkind failed to load: RuntimeError: deliberately broken"]
    assert load_spec("gtm").name == "gtm"  # everything else keeps working


def circle(y, mu):
    """y^2 + mu^2 = 1: the upper branch y = sqrt(1 - mu^2) folds at mu = 1."""
    return [y[0] ** 2 + mu**2 - 1.0]


def test_plugin_continuation_method_is_dispatched(example_site, on_path):
    """``method="fixed-step"`` runs the example plug-in: points exactly dmu apart on the exact
    branch (Newton to 1e-10), stopping at the first step past the fold (mu = 0.9; upsetlab's
    ``natural`` halves the step there and gets within dmu_min of the fold instead)."""
    from upsetlab.continuation import BranchStatus, continuation
    from upsetlab.continuation.api import available_methods

    on_path(example_site)
    assert "fixed-step" in available_methods()
    br = continuation(circle, [0.6], -0.8, (-1.0, 1.0), method="fixed-step",
                      options={"dmu": 0.1})  # fmt: skip
    np.testing.assert_allclose(br.mu, np.arange(-0.8, 0.95, 0.1), rtol=0, atol=1e-12)
    np.testing.assert_allclose(br.y[:, 0], np.sqrt(1.0 - br.mu**2), rtol=0, atol=1e-10)
    assert br.status == BranchStatus.FOLD_NOT_PASSED and "fixed step 0.1" in br.stop_reason
    assert br.method == "fixed-step"
    nat = continuation(circle, [0.6], -0.8, (-1.0, 1.0), method="natural", options={"dmu": 0.1})
    assert nat.mu[-1] > 0.99  # the built-in method is a different one


def test_unknown_method_names_the_plugin_methods(example_site, on_path):
    from upsetlab.continuation import continuation
    from upsetlab.errors import InputError

    on_path(example_site)
    with pytest.raises(InputError, match=r"method='nope': expected one of \(.*'fixed-step'\)"):
        continuation(circle, [0.6], -0.8, (-1.0, 1.0), method="nope")


def test_plugin_method_from_the_cli(example_site):
    """``upsetlab continue gtm --method fixed-step`` runs the plug-in end to end: equally
    spaced speeds (the default dmu, range/50 = 0.4 ft/s) from 120 down to 100 ft/s."""
    import json

    run = run_cli(["continue", "gtm", "--param", "V", "--from", "120", "--to", "100",
                   "--method", "fixed-step", "--json"], example_site)  # fmt: skip
    assert run.returncode == 0, run.stderr
    data = json.loads(run.stdout)
    v = np.array([p["mu"] for p in data["points"]])
    steps = np.diff(v)
    assert data["method"] == "fixed-step"
    assert np.allclose(steps, steps[0], rtol=0, atol=1e-9) and steps[0] < 0
    assert v[0] == pytest.approx(120.0) and v[-1] == pytest.approx(100.0)
    bad = run_cli(["continue", "gtm", "--param", "V", "--from", "120", "--to", "100",
                   "--method", "nope"], example_site)  # fmt: skip
    assert bad.returncode == 2 and "fixed-step" in bad.stderr


def test_ui_page_plugins_contract(example_site, broken_site, tmp_path, on_path):
    """The example's page is listed with its title and a build callable (not called here:
    the UI calls it); a page plug-in without build() or title is one warning and left out."""
    import warnings

    from upsetlab import plugins
    from upsetlab.errors import UpsetlabWarning

    bad = tmp_path / "site_badpage"
    install_dist(bad, "upsetlab-bad-page", "0.1",
                 {"upsetlab.ui_pages": {"nobuild": "upsetlab_bad_page:PAGE",
                                        "bad name": "upsetlab_bad_page:build"}},
                 None,
                 {"upsetlab_bad_page": "PAGE = object()\ndef build():\n    pass\n"})  # fmt: skip
    on_path(example_site)
    on_path(bad)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        pages = plugins.ui_page_plugins()
        again = plugins.ui_page_plugins()
    assert [p.name for p in pages] == ["example-kinds"] == [p.name for p in again]
    page = pages[0]
    assert page.title == "Component kinds (example plug-in)" and callable(page.build)
    assert page.to_dict()["distribution"] == "upsetlab-example-plugin"
    msgs = sorted(str(w.message) for w in caught if issubclass(w.category, UpsetlabWarning))
    assert msgs == [
        "plug-in bad name failed to load: the name is not a route segment (letters, digits, "
        "'-', '_')",
        "plug-in nobuild failed to load: no callable build()",
    ]  # each once, although listed twice
    from upsetlab_example_plugin.ui import kinds_table

    rows = kinds_table()  # what the page shows
    assert {r["model"] for r in rows} == {"gtm", "f16"} and all(r["kinds"] for r in rows)
