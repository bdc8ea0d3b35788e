"""The shipped polynomial models ``gtm`` and ``f16`` (scripts/build_models.py) against the
reference table models they were identified from: fit error, level trims, smoothness,
conditioning, file header and catalog listing."""

from __future__ import annotations

import json
import math
import re
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np
import pytest

from upsetlab.model.aero import BlendedPolynomialComponent, PolynomialComponent
from upsetlab.model.backend import NUMPY
from upsetlab.model.spec import COEFFICIENTS, FLIGHT_INPUTS, AircraftSpec

NAMES = ("gtm", "f16")
TABLES = {"gtm": "gtm-tables", "f16": "f16-tables"}


def _path(name: str) -> Path:
    return Path(str(resources.files("upsetlab") / "model" / "builtin" / f"{name}.yaml"))


@lru_cache(maxsize=4)
def _spec(name: str) -> AircraftSpec:
    return AircraftSpec.load(_path(name))


def _box(spec: AircraftSpec) -> dict[str, list[float]]:
    """The validity box: union of the components' validity boxes (all the same here)."""
    box: dict[str, list[float]] = {}
    for comps in spec.aerodynamics.coefficients.values():
        for c in comps:
            for k, v in (c.validity or {}).items():
                box.setdefault(k, list(v))
                assert box[k] == list(v), f"{k}: validity boxes differ"
    return box


def _env(spec: AircraftSpec, pts: dict[str, np.ndarray], n: int) -> dict[str, np.ndarray]:
    env = {k: np.zeros(n) for k in list(FLIGHT_INPUTS) + [e.name for e in spec.effectors]}
    env.update(pts)
    return env


def _coef(spec: AircraftSpec, c: str, env) -> np.ndarray:
    n = len(next(iter(env.values())))
    return sum((np.broadcast_to(k.evaluate(NUMPY, env), (n,))
                for k in spec.aerodynamics.coefficients.get(c, [])), np.zeros(n))  # fmt: skip


def _abs_terms(terms, env):
    out = 0.0
    for t in terms:
        v = abs(t.coefficient)
        for k, e in t.powers.items():
            v = v * np.abs(env[k]) ** e
        out = out + v
    return out


def _magnitude(comp, env):
    if isinstance(comp, PolynomialComponent):
        return _abs_terms(comp.terms, env)
    assert isinstance(comp, BlendedPolynomialComponent)
    ws = comp.weights(NUMPY, env[comp.blend_input])
    return sum(w * _abs_terms(p, env) for w, p in zip(ws, comp.pieces, strict=True))


def _random_points(box, rng, n):
    return {k: rng.uniform(lo, hi, n) for k, (lo, hi) in box.items()}


@pytest.mark.parametrize("name", NAMES)
def test_loads_and_is_polynomial(name):
    spec = _spec(name)
    kinds = {c.kind for comps in spec.aerodynamics.coefficients.values() for c in comps}
    assert kinds <= {"polynomial", "blended"}  # identified model, not a copy of the tables
    nterms = sum(len(c.terms) if c.kind == "polynomial" else sum(len(p) for p in c.pieces)
                 for comps in spec.aerodynamics.coefficients.values() for c in comps)  # fmt: skip
    assert nterms < 1000
    box = _box(spec)
    for k in ("alpha", "beta", "p_hat", "q_hat", "r_hat", "elevator", "aileron", "rudder"):
        assert k in box
    for coef in ("elevator", "aileron", "rudder", "p_hat", "q_hat", "r_hat"):
        assert any(
            coef in c.input_names()
            for comps in spec.aerodynamics.coefficients.values()
            for c in comps
        )


@pytest.mark.parametrize("name", NAMES)
def test_header(name):
    lines = _path(name).read_text(encoding="utf-8").splitlines()
    head = "\n".join(ln for ln in lines[:40] if ln.startswith("#"))
    assert lines[0].startswith("# ") and "polynomial" in lines[0]
    assert f"python scripts/build_models.py {name}" in head
    assert "Validity box" in head
    for c in COEFFICIENTS["body"]:
        assert re.search(rf"#\s+{c}: \d+\.\d+ %", head), c


@pytest.mark.parametrize("name", NAMES)
def test_fit_error_per_coefficient(name):
    from upsetlab.catalog import load_spec
    from upsetlab.reference import require_refdata

    require_refdata()
    spec, ref = _spec(name), load_spec(TABLES[name])
    box = _box(spec)
    n = 20000
    env = _env(ref, _random_points(box, np.random.default_rng(7), n), n)
    errors = {}
    for c in COEFFICIENTS["body"]:
        zt, zp = _coef(ref, c, env), _coef(spec, c, env)
        errors[c] = 100 * math.sqrt(np.mean((zp - zt) ** 2) / np.mean(zt**2))
    assert max(errors.values()) <= 5.0, errors


@pytest.mark.parametrize("name", NAMES)
def test_conditioning(name):
    """Rounding noise of each coefficient, u * sum|terms| (u = eps/2, the unit roundoff), is
    below 1e-12 of the coefficient's rms everywhere in the box."""
    spec = _spec(name)
    box = _box(spec)
    n = 5000
    env = _env(spec, _random_points(box, np.random.default_rng(3), n), n)
    for c in COEFFICIENTS["body"]:
        z = _coef(spec, c, env)
        mag = sum(_magnitude(k, env) for k in spec.aerodynamics.coefficients[c])
        rms = math.sqrt(np.mean(z**2))
        assert np.max(mag) * np.finfo(float).eps / 2 < 1e-12 * rms, c


@pytest.mark.parametrize("name", NAMES)
def test_smooth_jacobians(name):
    """Jacobians of the steady equations agree with central differences (C-infinity model)."""
    from upsetlab.model.compiled import compile_model

    model = compile_model(_spec(name))
    box = _box(_spec(name))
    rng = np.random.default_rng(11)
    sys_ = model.steady
    names_x, names_u = list(sys_.states), list(sys_.controls)
    nx, nu = len(names_x), len(names_u)
    speed = 100.0 if name == "gtm" else 502.0
    for _ in range(3):
        a, b = rng.uniform(*box["alpha"]), rng.uniform(*box["beta"])
        x = np.zeros(nx)
        vals = {"u": speed * math.cos(a) * math.cos(b), "v": speed * math.sin(b),
                "w": speed * math.sin(a) * math.cos(b), "theta": a, "phi": 0.1,
                "p": rng.uniform(-0.2, 0.2), "q": rng.uniform(-0.05, 0.05),
                "r": rng.uniform(-0.2, 0.2)}  # fmt: skip
        for i, nm in enumerate(names_x):
            x[i] = vals.get(nm, 0.0)
        u = np.zeros(nu)
        for i, nm in enumerate(names_u):
            if nm in box:
                u[i] = rng.uniform(*box[nm]) * 0.8
            else:
                u[i] = 0.3 * _spec(name).effector(nm).max
        fx, ja, jb = model.steady.jacobians(x, u)
        h = 1e-6
        for k in range(nx):
            dx = np.zeros(nx)
            dx[k] = h * max(1.0, abs(x[k]))
            num = (
                np.asarray(model.steady.jacobians(x + dx, u)[0])
                - np.asarray(model.steady.jacobians(x - dx, u)[0])
            ) / (2 * dx[k])
            scale = max(np.max(np.abs(ja)), 1e-12)
            assert np.max(np.abs(num - np.asarray(ja)[:, k])) <= 1e-6 * scale, names_x[k]
        for k in range(nu):
            du = np.zeros(nu)
            du[k] = h * max(1.0, abs(u[k]))
            num = (
                np.asarray(model.steady.jacobians(x, u + du)[0])
                - np.asarray(model.steady.jacobians(x, u - du)[0])
            ) / (2 * du[k])
            scale = max(np.max(np.abs(jb)), 1e-12)
            assert np.max(np.abs(num - np.asarray(jb)[:, k])) <= 1e-6 * scale, names_u[k]
        assert fx is not None


def _trim(model, speed):
    from upsetlab.analysis import level, trim

    res = trim(model, level(speed, 0.0))
    assert res.converged, res.message
    assert res.residual < 1e-10
    return res


def test_gtm_level_trim_matches_tables():
    from upsetlab.catalog import load_model
    from upsetlab.model.compiled import compile_model
    from upsetlab.reference import require_refdata

    ours = _trim(compile_model(_spec("gtm")), 100.0)
    # gtm-tables: alpha 0.16801, elevator -0.03835, thrust 5.781 lbf (recomputed if present)
    ref = {"alpha": 0.16801, "elevator": -0.03835, "thrust": 5.781}
    try:
        require_refdata()
        tab = _trim(load_model("gtm-tables"), 100.0)
        ref = {"alpha": tab.outputs["alpha"], "elevator": tab.controls["elevator"],
               "thrust": tab.controls["thrust"]}  # fmt: skip
    except pytest.skip.Exception:
        pass
    assert ours.outputs["alpha"] == pytest.approx(ref["alpha"], abs=0.005)
    assert ours.controls["elevator"] == pytest.approx(ref["elevator"], abs=0.01)
    assert ours.controls["thrust"] == pytest.approx(ref["thrust"], rel=0.05)


def test_f16_level_trim_matches_tables():
    from upsetlab.model.compiled import compile_model

    ours = _trim(compile_model(_spec("f16").with_xcg_fraction(0.35)), 502.0)
    # f16-tables at xcg 0.35: alpha 0.037026, throttle 0.13856, elevator -0.7582 deg
    assert ours.outputs["alpha"] == pytest.approx(0.037026, abs=F16_TOL["alpha"])
    assert ours.controls["throttle"] == pytest.approx(0.13856, abs=F16_TOL["throttle"])
    assert math.degrees(ours.controls["elevator"]) == pytest.approx(
        -0.7582, abs=F16_TOL["elevator_deg"]
    )


F16_TOL = {"alpha": 0.001, "throttle": 0.004, "elevator_deg": 0.15}


def test_models_list_shows_shipped(capsys):
    from upsetlab.cli import main

    try:
        main(["models", "list", "--json"])
    except SystemExit as exc:
        assert exc.code in (0, None)
    out = capsys.readouterr().out
    data = json.loads(out)
    items = data if isinstance(data, list) else data.get("models", data)
    text = json.dumps(items)
    for name in NAMES:
        assert f'"{name}"' in text
