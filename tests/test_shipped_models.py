"""The shipped polynomial models ``gtm`` and ``f16`` (scripts/build_models.py) against the
reference table models they were identified from: fit error, level trims, smoothness,
conditioning, file header and catalog listing."""

from __future__ import annotations

import json
import math
import re
import warnings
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
    ws = comp.piece_weights(NUMPY, env)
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
    # measured gtm 8813 (its compact blend has nonzero weight on two pieces at any alpha),
    # f16 1704; bounds ~10-15 % above guard the model's size against a careless rebuild
    assert nterms < {"gtm": 9800, "f16": 2000}[name]
    box = _box(spec)
    for k in ("alpha", "beta", "p_hat", "q_hat", "r_hat", "elevator", "aileron", "rudder"):
        assert k in box
    # the whole source envelope (issue 9): GTM DesignSim alpha -5..85 deg, beta +-45 deg;
    # Stevens & Lewis alpha -10..45 deg, beta +-30 deg; every surface over its full range
    alpha, beta = {"gtm": ((-5, 85), 45), "f16": ((-10, 45), 30)}[name]
    assert [math.degrees(v) for v in box["alpha"]] == pytest.approx(list(alpha))
    assert math.degrees(box["beta"][1]) == pytest.approx(beta)
    for e in spec.effectors:
        if e.unit == "angle":
            assert box[e.name] == pytest.approx([e.min, e.max]), e.name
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


# rms errors over the whole identified box, % of the tables' rms. F-16: measured (4,000 points
# here) CX 0.55, CY 1.10, CZ 0.13, Cl 4.11, Cm 0.64, Cn 4.96, bounds ~10-40 % above. GTM: the
# issue-9 target, 3 %, is the bound (measured CX 2.62, CY 2.21, CZ 0.91, Cl 1.97, Cm 1.10,
# Cn 2.44).
FIT_LIMITS = {
    "gtm": {"CX": 3.0, "CY": 3.0, "CZ": 3.0, "Cl": 3.0, "Cm": 3.0, "Cn": 3.0},
    "f16": {"CX": 0.7, "CY": 1.3, "CZ": 0.2, "Cl": 4.5, "Cm": 0.8, "Cn": 5.5},
}


@pytest.mark.parametrize("name", NAMES)
def test_fit_error_per_coefficient(name):
    from upsetlab.ident.fidelity import coefficient_errors
    from upsetlab.reference import require_refdata

    require_refdata()
    ce = coefficient_errors(name, TABLES[name], n_points=4000, seed=7)
    errors = {r["coefficient"]: r["rms_percent"] for r in ce.rows}
    for c, lim in FIT_LIMITS[name].items():
        assert errors[c] <= lim, (c, errors)


@pytest.mark.parametrize("name", NAMES)
def test_conditioning(name):
    """Rounding noise of each coefficient, u * sum|terms| (u = eps/2, the unit roundoff), is
    below 1e-10 of the coefficient's rms everywhere in the box (cancellation of at most about
    5.5 of float64's 16 digits, a ratio below 9.0e5; measured max sum|terms| / rms: GTM Cn
    6.2e5, the other GTM coefficients 7.2e3-2.8e5, F-16 9.8e3 (Cn))."""
    spec = _spec(name)
    box = _box(spec)
    n = 5000
    env = _env(spec, _random_points(box, np.random.default_rng(3), n), n)
    for c in COEFFICIENTS["body"]:
        z = _coef(spec, c, env)
        mag = sum(_magnitude(k, env) for k in spec.aerodynamics.coefficients[c])
        rms = math.sqrt(np.mean(z**2))
        assert np.max(mag) * np.finfo(float).eps / 2 < 1e-10 * rms, c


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


# level flight down to 54 ft/s: the tables' own level trim at 52 ft/s needs rudder -40.7 deg
# and aileron -21.0 deg, beyond the actuators' limits (+-30, +-20 deg) and the model's
# identified box, which cannot hold it (the model holds its inputs to the box: no trim there)
GTM_CASES = (
    [{"kind": "level", "V": v} for v in (120.0, 100.0, 90.0, 80.0, 72.0, 64.0, 57.0, 54.0)]
    + [{"kind": "climb", "V": v, "gamma": math.radians(3.0)} for v in (110.0, 90.0, 75.0, 62.0)]
    + [{"kind": "turn", "V": v, "bank": math.radians(30.0)} for v in (110.0, 90.0, 75.0, 66.0)]
)


@lru_cache(maxsize=2)
def _trim_family(name: str):
    from upsetlab.ident.fidelity import default_cases, trim_comparison

    cases = GTM_CASES if name == "gtm" else [
        c for c in default_cases(TABLES[name]) if c["kind"] == "level"
        or c["V"] in (502.0, 300.0)]  # fmt: skip
    return trim_comparison(name, TABLES[name], cases)


def test_gtm_trims_vs_tables():
    """16 trims 54-120 ft/s (level, 3-deg climb, 30-deg-bank turn; alpha 6-54 deg)."""
    from upsetlab.reference import require_refdata

    require_refdata()
    tc = _trim_family("gtm")
    s = tc.summary()
    assert s["converged"] == s["cases"] == 16
    # issue-9 targets alpha 0.5 deg, thrust 3 %, elevator 1 deg: all met on these 16 (shipped
    # gtm, stop 22: max 0.12 deg, 1.93 %, 0.76 deg; for alpha <= 31 deg 0.03 and 0.09 deg)
    low = [r for r in tc.rows if math.degrees(r["alpha_b"]) <= 31.0]
    assert len(low) >= 9
    assert max(abs(r["d_alpha_deg"]) for r in low) <= 0.5
    assert max(abs(r["d_elevator_deg"]) for r in low) <= GTM_TRIM["elevator_low_deg"]
    assert s["max_d_alpha_deg"] <= GTM_TRIM["alpha_deg"], s
    assert s["max_d_power_percent"] <= GTM_TRIM["thrust_percent"], s
    assert s["max_d_elevator_deg"] <= GTM_TRIM["elevator_deg"], s
    # no target for the lateral controls: past the stall (level 54-57 ft/s, alpha 50-54 deg)
    # the trims balance small lateral moments with large aileron and rudder; measured 3.35
    # deg of aileron (54 ft/s) and 2.03 deg of rudder (57 ft/s), bounds ~10 % above
    assert s["max_d_aileron_deg"] <= GTM_TRIM["aileron_deg"], s
    assert s["max_d_rudder_deg"] <= GTM_TRIM["rudder_deg"], s


# the issue-9 targets are the bounds of alpha, thrust and elevator (measured: see the test);
# elevator up to alpha 31 deg measured 0.09 deg, bound 0.2 (a rebuild on another machine
# picks slightly different terms)
GTM_TRIM = {"alpha_deg": 0.5, "thrust_percent": 3.0, "elevator_deg": 1.0,
            "elevator_low_deg": 0.2, "aileron_deg": 3.7, "rudder_deg": 2.3}  # fmt: skip
# measured median 2.2 %, 90th percentile 9.8 % on these trims (40 trims, docs: 2.7 %,
# 12.5 %); the targets 5 % and 15 % are the bounds
GTM_EIG = {"median": 0.05, "p90": 0.15}


def test_gtm_eigenvalues_vs_tables():
    """|dl| / (|l| + 0.05) over the 8 eigenvalues of every trim of the family, paired."""
    from upsetlab.reference import require_refdata

    require_refdata()
    s = _trim_family("gtm").summary()
    assert s["eig_err_median"] <= GTM_EIG["median"], s
    assert s["eig_err_p90"] <= GTM_EIG["p90"], s


def test_gtm_level_branch_special_points():
    """The tables' level-flight branch in V: thrust limit ~73.1 ft/s (alpha ~31 deg), rudder
    limit ~53.9 ft/s (alpha ~54 deg) and its end ~50.9 ft/s where the rudder leaves its table;
    the model's two limits within 1.5 ft/s and its branch ending at its rudder's box."""
    from upsetlab.bifurcation.fidelity import branch_comparison
    from upsetlab.reference import require_refdata

    require_refdata()
    bc = branch_comparison("gtm", "gtm-tables")
    thrust = bc.pair("actuator-limit", "thrust max")
    assert thrust is not None and thrust["mu_b"] == pytest.approx(73.1, abs=0.3)
    # measured 73.11 vs 73.08 ft/s
    assert thrust["mu_a"] is not None and abs(thrust["d_mu"]) <= 1.5, thrust
    rudder = bc.pair("actuator-limit", "rudder min")
    assert rudder is not None and rudder["mu_b"] == pytest.approx(53.86, abs=0.3)
    # measured 53.95 vs 53.86 ft/s
    assert rudder["mu_a"] is not None and abs(rudder["d_mu"]) <= 1.5, rudder
    # the tables' end near 50.9 ft/s (alpha 57.6 deg) is where the rudder needed leaves its
    # table (-45 deg, an honest table stop), not a fold; the model's box holds the rudder to
    # its actuator range (+-30 deg), so its branch ends soon after the rudder limit, where the
    # rudder needed lies beyond the box (measured 53.82 ft/s, a degenerate direction along
    # the rudder); neither has a fold (docs/shipped_models.md)
    end = [p for p in bc.points_b if p["kind"] == "table-range"]
    assert end and end[0]["mu"] == pytest.approx(50.94, abs=0.3)
    assert math.degrees(end[0]["alpha"]) == pytest.approx(57.6, abs=0.5)
    assert "degenerate direction" in bc.stop_a and "rudder" in bc.stop_a, bc.stop_a
    assert rudder["mu_a"] - 1.5 < min(p["mu"] for p in bc.points_a) < rudder["mu_a"]
    assert not [p for p in bc.points_a if p["kind"] == "fold"]


def test_f16_trims_vs_tables():
    """Level trims 140-900 ft/s and climbs/turns at 300 and 502 ft/s (xcg 0.35 as the
    tables): alpha within 0.2 deg and throttle within 0.01 (issue 9)."""
    from upsetlab.reference import require_refdata

    require_refdata()
    tc = _trim_family("f16")
    s = tc.summary()
    assert s["converged"] == s["cases"]
    assert min(r["V"] for r in tc.rows) == 140.0 and max(r["V"] for r in tc.rows) == 900.0
    assert s["max_d_alpha_deg"] <= 0.2, s
    assert s["max_d_power"] <= F16_THROTTLE, s


F16_THROTTLE = 0.01


def test_f16_eigenvalues_vs_tables():
    """Eigenvalues at 200, 300, 502 and 700 ft/s; the 502 ft/s unstable (pitch) root within
    10 % of the tables' (+0.098 1/s; the former fit gave +0.163)."""
    from upsetlab.reference import require_refdata

    require_refdata()
    tc = _trim_family("f16")
    by_v = {e["case"]["V"]: e for e in tc.eigenvalues if e["case"]["kind"] == "level"}
    for v in (200.0, 300.0, 502.0, 700.0):
        e = by_v[v]
        # measured medians 3.1, 3.0, 1.0, 6.1 %
        assert np.median(e["errors"]) <= F16_EIG_MEDIAN, (v, e["errors"])
    e = by_v[502.0]
    b, a = np.asarray(e["b"]), np.asarray(e["a"])
    k = int(np.argmax(b.real))
    assert b[k].real == pytest.approx(0.098, abs=0.003) and abs(b[k].imag) < 1e-9
    assert abs(a[k] - b[k]) <= 0.10 * abs(b[k]), (a[k], b[k])


F16_EIG_MEDIAN = 0.10


@pytest.mark.parametrize("name", NAMES)
def test_full_elevator_step_stays_finite_and_warns(name):
    """A full in-limit elevator step in either direction from the level trim (100 ft/s GTM,
    502 ft/s F-16): 10 s, every state finite (the former fits went non-finite within about
    1 s, Cm ~1e8); leaving the identified box is flagged."""
    from upsetlab.errors import UpsetlabWarning
    from upsetlab.model.compiled import compile_model
    from upsetlab.sim import simulate

    spec = _spec(name)
    model = compile_model(spec)
    speed = 100.0 if name == "gtm" else 502.0
    tr = _trim(model, speed)
    el = spec.effector("elevator")
    left = []
    for target in (el.min, el.max):
        ctl = dict(tr.controls)
        ctl["elevator"] = (
            np.array([0.0, 0.5, 0.6]),
            np.array([tr.controls["elevator"], tr.controls["elevator"], target]),
        )
        init = {"V": speed, "alpha": tr.outputs["alpha"], "theta": tr.state["theta"],
                "h": 10000.0}  # fmt: skip
        with warnings.catch_warnings(record=True) as rec:
            warnings.simplefilter("always")
            res = simulate(model, init, ctl, 10.0, stop_at_ground=False)
        flagged = [w for w in rec if issubclass(w.category, UpsetlabWarning)
                   and "leaves the identified range" in str(w.message)]  # fmt: skip
        assert res.stop_reason == "end time reached", (target, res.stop_reason)
        assert res.time[-1] == pytest.approx(10.0)
        assert all(np.all(np.isfinite(v)) for v in res.states.values())
        assert np.max(np.abs(res["Cm"])) < 5.0  # bounded (held inputs), unlike 1e8 before
        # warned exactly when it left the box (events, warnings list and UpsetlabWarning agree)
        assert bool(flagged) == res.left_identified_range == bool(res.warnings)
        left.append(res.left_identified_range)
    # measured: the GTM's nose-up step stays inside (alpha 9.7-28.7 deg), every other step
    # tumbles out of the box within 1.5 s
    assert left == ([False, True] if name == "gtm" else [True, True])


# how each damage case trims at 100 ft/s (as tests/reference/test_gtm_damage.py does on the
# tables): "beta" = level with beta = 0 and all four effectors; "lost" = V, gamma, psi_dot with
# bank and sideslip free and the rudder held at 0 (rudder or fin gone) or the aileron held at
# its -20 deg limit (left wingtip: the right aileron alone cannot balance the roll)
DAMAGE_TRIMS = {"rudder": ("lost", None), "vertical_tail": ("lost", None),
                "left_outboard_flap": ("beta", None), "left_wingtip": ("lost", -20.0),
                "left_elevator": ("beta", None), "left_stabilizer": ("beta", None)}  # fmt: skip


def _damaged_trim(model, case):
    from upsetlab.analysis import level, trim
    from upsetlab.analysis.motions import SteadyMotion

    mode, held = DAMAGE_TRIMS[case]
    params = {f"damage.{case}": 1.0}
    if mode == "beta":
        return trim(model, level(100.0), params=params)
    stuck = {"rudder": 0.0} if held is None else {"aileron": math.radians(held)}
    return trim(model, SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0}), params=params,
                stuck=stuck)  # fmt: skip


def test_gtm_damaged_trims_vs_tables():
    """Each DesignSim damage case, fully damaged, trimmed at 100 ft/s with the roll and yaw
    it needs: the fitted increments of the shipped gtm give the tables' trim."""
    from upsetlab.catalog import load_model
    from upsetlab.model.compiled import compile_model
    from upsetlab.reference import require_refdata

    require_refdata()
    ours, tab = compile_model(_spec("gtm")), load_model("gtm-tables")
    assert sorted(d.name for d in _spec("gtm").damage) == sorted(DAMAGE_TRIMS)
    for case in DAMAGE_TRIMS:
        a, b = _damaged_trim(ours, case), _damaged_trim(tab, case)
        assert a.converged and b.converged, (case, a.message, b.message)
        d_alpha = math.degrees(abs(a.outputs["alpha"] - b.outputs["alpha"]))
        assert d_alpha <= DMG["alpha_deg"], (case, d_alpha)
        for k in ("phi",):
            d = math.degrees(abs(a.state[k] - b.state[k]))
            assert d <= DMG["angle_deg"], (case, k, d)
        d_beta = math.degrees(abs(a.outputs["beta"] - b.outputs["beta"]))
        assert d_beta <= DMG["angle_deg"], (case, "beta", d_beta)
        for sname in ("elevator", "aileron", "rudder"):
            d = math.degrees(abs(a.controls[sname] - b.controls[sname]))
            assert d <= DMG["surface_deg"], (case, sname, d)


# measured on the shipped gtm (stop 22): alpha <= 0.47 deg (left elevator), bank <= 0.53 deg
# and sideslip <= 0.69 deg (left wingtip), surfaces <= 0.84 deg (the left wingtip's rudder);
# a margin of ~20-30 %
DMG = {"alpha_deg": 0.6, "angle_deg": 0.9, "surface_deg": 1.05}


def test_gtm_vertical_tail_fraction_continuation_vs_tables():
    """Continuation in the vertical-tail damage fraction 0..1 (rudder held at 0, V, gamma,
    psi_dot regulated): the shipped gtm loses directional balance at a fold diagnosed as on
    the tables (tests/reference/test_gtm_damage.py), then runs into the aileron's limit."""
    import math

    from upsetlab.analysis.motions import SteadyMotion
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.catalog import load_model
    from upsetlab.reference import require_refdata

    require_refdata()
    motion = SteadyMotion(100.0, {"gamma": 0.0, "psi_dot": 0.0})
    out = {}
    for name in ("gtm", "gtm-tables"):
        out[name] = continue_trim(load_model(name), motion, "damage.vertical_tail", (0.0, 1.0),
                                  stuck={"rudder": 0.0})  # fmt: skip
    folds = {n: [sp for sp in br.special_points if sp.kind == "fold"] for n, br in out.items()}
    assert len(folds["gtm"]) == len(folds["gtm-tables"]) == 1
    f, t = folds["gtm"][0], folds["gtm-tables"][0]
    # measured f = 0.6160 against the tables' 0.6260; 0.02 is 2 % of the fraction's range
    assert f.mu == pytest.approx(t.mu, abs=0.02)
    assert f.diagnosis["primary"] == t.diagnosis["primary"] == "transmission-zero-at-origin"
    # the sideslip and bank there are small on both (measured 1.6 / 1.1 deg against 3.5 / 2.7
    # deg: near the fold the trims move fast with f, so the angles at it differ more)
    assert 0.0 < math.degrees(f.outputs["beta"]) < 5.0
    # past the fold the aileron needed reaches its limit (-20 deg; measured at f = 0.5927),
    # then leaves the identified box, where the branch stops (a degenerate direction)
    br = out["gtm"]
    lim = [sp for sp in br.special_points if sp.kind == "actuator-limit"]
    assert [(sp.info["effector"], sp.info["bound"]) for sp in lim] == [("aileron", "min")]
    assert lim[0].mu < f.mu and br.stop_reason.startswith("degenerate direction")
    # the complex pair that crosses next to the fold is located here (smooth model): Hopf
    # points at f = 0.6139 and 0.6047 (the tables bracket a stability change near 0.626)
    hopf = [sp.mu for sp in br.special_points if sp.kind == "hopf"]
    assert len(hopf) == 2 and all(abs(h - f.mu) < 0.02 for h in hopf)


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
