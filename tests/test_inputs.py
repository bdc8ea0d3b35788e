"""Input hardening (upsetlab.model.inputs, units, modifications): files, quantities, domains.

Property-based tests (hypothesis) of the spec loader and of the command-line parsers, and one
test for each class of bad input: files that are not regular or too large, YAML alias bombs and
deep nesting, syntax errors with line and column, tags, duplicate keys, quantities of the wrong
dimension, duplicate and unknown names, physically impossible parameters, output paths, resource
requests, and user functions that raise.
"""

from __future__ import annotations

import json
import math
import os
import re

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from upsetlab.errors import InputError, ModelDefinitionError, SpecFileError, UpsetlabError
from upsetlab.model import inputs as I
from upsetlab.model.spec import AircraftSpec
from upsetlab.model.units import _QUANTITY_UNITS, parse_quantity
from upsetlab.modifications import parse_assignments

FAST = settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])


# -- files ------------------------------------------------------------------------------------
def test_fifo_device_and_directory_are_refused_without_reading(tmp_path):
    fifo = tmp_path / "pipe.yaml"
    os.mkfifo(fifo)
    for path, what in [(fifo, "FIFO"), ("/dev/zero", "device"), (tmp_path, "directory")]:
        with pytest.raises(SpecFileError, match=what):
            AircraftSpec.load(path)


def test_file_larger_than_the_limit_is_refused_before_reading(tmp_path):
    big = tmp_path / "big.yaml"
    with open(big, "wb") as f:
        f.truncate(I.MAX_SPEC_BYTES + 1)  # sparse: nothing is written
    with pytest.raises(SpecFileError, match=f"at most {I.MAX_SPEC_BYTES}"):
        AircraftSpec.load(big)


def test_files_without_a_reported_size_are_bounded(monkeypatch):
    # /proc files report size 0; the read stops at max_bytes + 1 all the same
    with pytest.raises(SpecFileError, match="more than 10 bytes"):
        I.read_bytes("/proc/self/status", max_bytes=10)


def test_alias_bomb_is_refused_and_small_aliases_pass():
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 9):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]")
    with pytest.raises(SpecFileError, match="alias"):
        I.load_yaml("\n".join(lines))
    data = I.load_yaml("\n".join(lines[:3]))  # 10 + 100 + 1000 leaves: within budget
    assert len(data["a2"]) == 10 and data["a2"][0][0] == ["x"] * 10


def test_recursive_alias_is_refused():
    with pytest.raises(SpecFileError, match="recursive"):
        I.load_yaml("a: &a [1, *a]\nb: *a\n")


@pytest.mark.parametrize(
    "text",
    [
        "[" * 5000 + "]" * 5000,
        "{a: " * 3000 + "1" + "}" * 3000,
        "a:\n" + "".join(" " * (i + 1) + "a:\n" for i in range(2000)),
    ],
)
def test_deep_nesting_is_refused_with_its_position(text):
    # our composer's limit, or libyaml's own (PyYAML >= 6.0.4 stops flow nesting at 1000
    # levels before the composer sees it): either way one line with the position
    msg = r"line \d+, column \d+: (nesting deeper than 100|exceeded maximum nesting depth)"
    with pytest.raises(SpecFileError, match=msg):
        I.load_yaml(text)


def test_nesting_at_the_limit_loads():
    depth = I.MAX_YAML_DEPTH
    assert I.load_yaml("[" * depth + "]" * depth) is not None


def test_syntax_error_keeps_line_and_column(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("schema: upsetlab.aircraft/1\nname: [x\nmass: 2\n")
    with pytest.raises(
        SpecFileError, match=r"line 3, column 5: (did not find )?expected ',' or ']'"
    ):
        AircraftSpec.load(p)


def test_duplicate_keys_are_refused_with_both_lines():
    with pytest.raises(SpecFileError, match=r"line 3.*'name' appears twice \(first on line 2"):
        I.load_yaml("schema: s\nname: x\nname: y\n")


@pytest.mark.parametrize(
    "tag", ["!!python/object/apply:os.system [ls]", "!!python/name:os.system", "!custom x"]
)
def test_tags_are_refused(tag):
    with pytest.raises(SpecFileError, match="tag .* is refused"):
        I.load_yaml(f"name: {tag}\n")


def test_non_utf8_and_nul_bytes_give_the_line(tmp_path):
    p = tmp_path / "x.yaml"
    p.write_bytes(b"schema: a\nname: \xff\n")
    with pytest.raises(SpecFileError, match="line 2: byte 0xff is not UTF-8"):
        AircraftSpec.load(p)
    p.write_bytes(b"schema: a\n\x00")
    with pytest.raises(SpecFileError, match="line 2: NUL byte"):
        AircraftSpec.load(p)


def test_huge_integer_is_a_spec_error_not_a_value_error():
    with pytest.raises(SpecFileError, match="too many digits"):
        I.load_yaml("mass: 1" + "0" * 5000)


def test_csv_reader_refuses_devices_and_fifos(tmp_path):
    from upsetlab.ident.data import load_data

    fifo = tmp_path / "d.csv"
    os.mkfifo(fifo)
    for path, what in [("/dev/zero", "device"), (fifo, "FIFO"), (tmp_path / "no.csv", "exist")]:
        with pytest.raises(InputError, match=what):
            load_data(path)
    (tmp_path / "e.csv").write_text("")
    with pytest.raises(InputError, match="empty"):
        load_data(tmp_path / "e.csv")


# -- the loader: properties -------------------------------------------------------------------
_scalars = (
    st.none()
    | st.booleans()
    | st.integers(-(10**6), 10**6)
    | st.text(max_size=8)
    | st.floats(allow_nan=False, allow_infinity=False)
)
_docs = st.recursive(_scalars, lambda c: st.lists(c, max_size=4) | st.dictionaries(
    st.text(min_size=1, max_size=6), c, max_size=4), max_leaves=30)  # fmt: skip


@FAST
@given(_docs)
def test_loader_round_trips_plain_data(doc):
    # what our writer writes, our reader reads back (strings such as "0E0" or "1e5", which the
    # YAML 1.2 reader takes as numbers, are quoted by the writer); and on text that PyYAML's own
    # YAML 1.1 writer produces, the reader agrees with PyYAML except on such number-like strings
    assert I.load_yaml(I.dump_yaml(doc)) == doc
    text = yaml.safe_dump(doc)
    if "e" not in text.lower():
        assert I.load_yaml(text) == yaml.safe_load(text)


@FAST
@given(st.text(max_size=200))
def test_loader_on_any_text_returns_data_or_a_spec_error(text):
    try:
        I.load_yaml(text)
    except SpecFileError as exc:
        assert "\n" not in str(exc)


_GTM = None


def _gtm_dict():
    global _GTM
    if _GTM is None:
        from upsetlab.catalog import _builtin_dir

        _GTM = I.load_yaml_file(_builtin_dir() / "gtm.yaml")
    return json.loads(json.dumps(_GTM))


def _paths(d, prefix=()):
    if isinstance(d, dict):
        for k, v in d.items():
            yield (*prefix, k)
            yield from _paths(v, (*prefix, k))
    elif isinstance(d, list):
        for i, v in enumerate(d[:3]):
            yield (*prefix, i)
            yield from _paths(v, (*prefix, i))


_GTM_PATHS = None


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_spec_with_any_field_replaced_is_a_spec_or_a_one_line_error(data):
    global _GTM_PATHS
    base = _gtm_dict()
    base["aerodynamics"]["coefficients"] = {"CY": base["aerodynamics"]["coefficients"]["CY"]}
    if _GTM_PATHS is None:
        _GTM_PATHS = [p for p in _paths(base) if len(p) < 7]
    path = data.draw(st.sampled_from(_GTM_PATHS))
    value = data.draw(_docs | st.sampled_from([-1.0, 0.0, 1e308, -1e-300, float("nan"), "1.5"]))
    node = base
    for k in path[:-1]:
        node = node[k]
    node[path[-1]] = value
    try:
        spec = AircraftSpec.from_dict(base)
    except ModelDefinitionError as exc:
        assert "\n" not in str(exc) and len(str(exc)) < 2000
        return
    assert spec.mass.mass > 0 and spec.mass.inertia.Ixx > 0


# -- quantities -------------------------------------------------------------------------------
_UNITS = sorted(_QUANTITY_UNITS)


@FAST
@given(st.floats(-1e12, 1e12, allow_nan=False), st.sampled_from(_UNITS), st.booleans())
def test_quantity_value_times_unit_factor(x, unit, space):
    dim, k = _QUANTITY_UNITS[unit]
    value, got = parse_quantity(f"{x!r}{' ' if space else ''}{unit}", expected=dim)
    assert got == dim
    assert value == x * k  # one multiplication: exact


@FAST
@given(
    st.floats(-1e6, 1e6, allow_nan=False),
    st.sampled_from(_UNITS),
    st.sampled_from(["velocity", "angle", "length", "angular_rate", "force", "mass", "none"]),
)
def test_quantity_of_another_dimension_is_refused(x, unit, expected):
    dim = _QUANTITY_UNITS[unit][0]
    if dim == expected:
        return
    with pytest.raises(InputError, match="--opt: .* expected "):
        parse_quantity(f"{x!r}{unit}", field="--opt", expected=expected)


@FAST
@given(st.text(max_size=30))
def test_quantity_of_any_text_is_a_finite_number_or_an_input_error(text):
    try:
        value, _ = parse_quantity(text, field="--q")
    except InputError as exc:
        assert str(exc).startswith("--q: ") and "\n" not in str(exc)
        return
    assert math.isfinite(value)


@pytest.mark.parametrize("text", ["nan", "inf", "-inf", "1e400", "0x10", "1_000", "", "5 deg deg"])
def test_quantity_words_and_overflow_are_refused(text):
    with pytest.raises(InputError, match="--q"):
        parse_quantity(text, field="--q")


def test_speed_in_degrees_is_refused_with_what_was_expected():
    with pytest.raises(InputError, match=r"--speed: '5deg' is an angle \(deg\), expected a speed"):
        parse_quantity("5deg", field="--speed", expected="velocity")
    assert parse_quantity("60kt", expected="velocity")[0] == pytest.approx(101.2685914, rel=1e-9)


# -- assignments ------------------------------------------------------------------------------
_names = st.from_regex(r"[A-Za-z][A-Za-z0-9_]{0,6}(\.[a-z]{1,5})?", fullmatch=True)


@FAST
@given(st.dictionaries(_names, st.floats(-1e9, 1e9, allow_nan=False), max_size=6))
def test_assignments_round_trip(values):
    text = ",".join(f"{k}={v!r}" for k, v in values.items())
    assert parse_assignments(text, "--x") == values


@FAST
@given(_names, st.floats(-1e3, 1e3, allow_nan=False), st.floats(-1e3, 1e3, allow_nan=False))
def test_assignments_refuse_a_name_given_twice(name, a, b):
    with pytest.raises(InputError, match=f"--x: '{name}' is given twice"):
        parse_assignments(f"{name}={a!r},{name}={b!r}", "--x")


@FAST
@given(st.text(max_size=40))
def test_assignments_of_any_text_are_a_mapping_or_an_input_error(text):
    try:
        out = parse_assignments(text, "--x")
    except InputError as exc:
        assert str(exc).startswith("--x") and "\n" not in str(exc)
        return
    assert all(math.isfinite(v) for v in out.values())


def test_assignments_refuse_unknown_names_with_the_valid_ones_and_wrong_dimensions():
    dims = {"V": "velocity", "alpha": "angle", "h": "length"}
    with pytest.raises(InputError, match=r"'foo' is unknown \(expected one of V, alpha, h\)"):
        parse_assignments("foo=1", "--initial", dims)
    with pytest.raises(InputError, match=r"--initial V: '5deg' is an angle"):
        parse_assignments("V=5deg", "--initial", dims)
    assert parse_assignments("V=50m/s,alpha=2deg", "--initial", dims) == {
        "V": pytest.approx(50 / 0.3048, rel=1e-15),
        "alpha": pytest.approx(math.radians(2)),
    }


# -- physical domains -------------------------------------------------------------------------
@pytest.mark.parametrize("name, value, what", [
    ("mass", -1.0, "a mass > 0"), ("mass", 0.0, "a mass > 0"), ("Ixx", -5.0, "inertia > 0"),
    ("weight", 0.0, "a weight > 0"), ("g", -32.2, "gravitational"),
    ("elevator.effectiveness", 1.5, r"\[0, 1\]"), ("engine.factor", -1.0, ">= 0"),
    ("altitude", -1e5, "atmosphere"), ("mass", float("nan"), "not finite"),
])  # fmt: skip
def test_impossible_parameters_are_refused_with_the_field(name, value, what):
    with pytest.raises(InputError, match=f"^{name}: .*{what}"):
        I.check_parameter(name, value)


def test_zero_gravity_is_allowed():
    # a torque-free rigid-body check (tests/test_dynamics.py) runs at g = 0
    assert I.check_parameter("g", 0.0) == 0.0


def test_atmosphere_range_is_the_models_own():
    lo, hi = I.ATMOSPHERE_RANGE_FT["us1976"]
    assert lo == pytest.approx(-5000 / 0.3048) and hi == pytest.approx(47000 / 0.3048)
    I.check_parameter("altitude", hi, atmosphere="us1976")
    with pytest.raises(InputError, match="us1976 atmosphere"):
        I.check_parameter("altitude", hi + 1.0, atmosphere="us1976")


def test_inertia_triangle_inequality_and_definiteness():
    ok = {"Ixx": 1.0, "Iyy": 2.0, "Izz": 2.5, "Ixy": 0.0, "Ixz": 0.1, "Iyz": 0.0}
    I.check_inertia(ok)
    with pytest.raises(InputError, match="triangle inequality"):
        I.check_inertia({**ok, "Izz": 50.0})
    with pytest.raises(InputError, match="positive definite"):
        I.check_inertia({**ok, "Ixz": 10.0})


@FAST
@given(st.floats(-100, 100), st.floats(0, 100))
def test_parameter_range_inside_the_domain_iff_both_ends_are(lo, width):
    hi = lo + width
    if lo > 0:
        I.check_parameter_range("mass", lo, hi)
    else:
        with pytest.raises(InputError, match="mu_range: mass from .* leaves the physical domain"):
            I.check_parameter_range("mass", lo, hi)


# -- resource requests and output paths -------------------------------------------------------
@pytest.mark.parametrize("value", [2.5, True, "10", -1, 0, 10**7, None])
def test_counts_must_be_whole_and_bounded(value):
    with pytest.raises(InputError, match="max_steps"):
        I.check_count(value, "max_steps", high=10**6)


def test_output_paths_are_checked(tmp_path):
    with pytest.raises(InputError, match="folder .* does not exist"):
        I.check_output_path(tmp_path / "no" / "x.csv", "--csv", (".csv",))
    with pytest.raises(InputError, match=r"extension '.xlsx' \(expected one of .csv\)"):
        I.check_output_path(tmp_path / "x.xlsx", "--csv", (".csv",))
    with pytest.raises(InputError, match="is a folder"):
        I.check_output_path(tmp_path, "--csv", (".csv",))
    assert I.check_output_path(tmp_path / "x.CSV", "--csv", (".csv",)).name == "x.CSV"


def test_continuation_options_counts_and_types():
    from upsetlab.continuation import ContinuationOptions

    for bad, field in [({"max_steps": 2.5}, "max_steps"), ({"max_steps": 10**9}, "max_steps"),
                       ({"ds": "0.1"}, "ds"), ({"detect_hopf": "no"}, "detect_hopf"),
                       ({"stop_at": "hopf"}, "stop_at"), ({"events": 5}, "events")]:  # fmt: skip
        with pytest.raises(InputError, match=f"options.{field}"):
            ContinuationOptions.from_any(bad).validate()
    ContinuationOptions.from_any({"max_steps": 10.0}).validate()  # a whole float is a count


def test_identification_candidate_count_is_bounded_before_generation():
    from upsetlab.ident.mof import MAX_CANDIDATES, candidate_terms

    with pytest.raises(InputError, match=f"candidate terms \\(expected at most {MAX_CANDIDATES}"):
        candidate_terms([f"x{i}" for i in range(14)], 12)
    # the count is exact: 3 inputs with exponents up to (4, 3, 2): 5 * 4 * 3 = 60 terms
    assert len(candidate_terms(["a", "b", "c"], {"a": 4, "b": 3, "c": 2})) == 60


# -- the API boundaries -----------------------------------------------------------------------
@pytest.fixture(scope="module")
def gtm():
    from upsetlab.catalog import load_model

    return load_model("gtm")


X0 = {"V": 100.0, "alpha": 0.05, "theta": 0.05, "h": 1000.0}


@pytest.mark.parametrize("kw, field", [
    ({"duration": 1e9}, "duration/dt"), ({"duration": 10.0, "dt": 1e-9}, "duration/dt"),
    ({"duration": 1.0, "dt": "0.01"}, "dt"), ({"duration": True}, "duration"),
    ({"duration": 1.0, "chunk_steps": 2.5}, "chunk_steps"), ({"duration": 1.0, "method": "x"},
    "method"), ({"duration": 1.0, "params": {"mass": -1.0}}, "mass"),
    ({"duration": 1.0, "params": {"Ixz": 1e9}}, "inertia"),
])  # fmt: skip
def test_simulate_refuses_bad_requests_before_running(gtm, kw, field):
    from upsetlab.sim import simulate

    with pytest.raises(InputError, match=field):
        simulate(gtm, X0, **kw)


def test_simulate_without_a_velocity_is_refused(gtm):
    from upsetlab.sim import simulate

    with pytest.raises(InputError, match="initial: no velocity given"):
        simulate(gtm, {"h": 1000.0}, duration=1.0)


def test_user_functions_that_raise_reach_the_user_with_their_message(gtm):
    from upsetlab.sim import simulate

    def bad(t):
        raise ValueError("table ends at 3 s")

    with pytest.raises(InputError, match="controls.elevator: .*ValueError: table ends at 3 s"):
        simulate(gtm, X0, {"elevator": bad}, duration=1.0)
    with pytest.raises(InputError, match="events\\[0\\] raised ZeroDivisionError"):
        simulate(gtm, X0, duration=1.0, events=[lambda t, x: 1 / 0])
    with pytest.raises(InputError, match="controls.elevator: command is nan"):
        simulate(gtm, X0, {"elevator": lambda t: np.full_like(t, np.nan)}, duration=1.0)


def test_commands_beyond_limits_are_flagged_and_the_run_goes_on(gtm):
    from upsetlab.errors import UpsetlabWarning
    from upsetlab.sim import simulate

    with pytest.warns(UpsetlabWarning, match="controls.elevator: command 57.2958 deg is beyond"):
        res = simulate(gtm, X0, {"elevator": 1.0}, duration=0.2)
    assert res.time[-1] == pytest.approx(0.2) and len(res.warnings) == 1
    assert res.to_dict()["warnings"] == res.warnings
    # the sim system clamps at the limit: the run equals one with the command at the limit
    lim = simulate(gtm, X0, {"elevator": gtm.spec.effector("elevator").max}, duration=0.2)
    np.testing.assert_allclose(res["q"], lim["q"], rtol=0, atol=1e-12)


def test_continuation_in_mass_through_zero_is_refused(gtm):
    from upsetlab.analysis.motions import level
    from upsetlab.bifurcation.trim_branch import continue_trim

    with pytest.raises(InputError, match="mu_range: mass from -1 to 10 leaves the physical"):
        continue_trim(gtm, level(100.0, 0.0), "mass", (-1.0, 10.0), start=5.0)


def test_altitude_outside_the_atmosphere(gtm):
    from upsetlab.analysis.motions import level
    from upsetlab.analysis.trim import trim
    from upsetlab.errors import UpsetlabWarning

    # the API flags it (the atmosphere's guard holds the air data at the boundary) ...
    with pytest.warns(UpsetlabWarning, match="atmosphere's range"):
        trim(gtm, level(100.0, -1e5))
    # ... a continuation range or a simulation start outside it is refused
    with pytest.raises(InputError, match="mu_range: altitude from -1e\\+06.*us1976 atmosphere"):
        from upsetlab.bifurcation.trim_branch import continue_trim

        continue_trim(gtm, level(100.0, 0.0), "altitude", (-1e6, 0.0), start=0.0)
    from upsetlab.sim import simulate

    with pytest.raises(InputError, match="initial h: .*us1976 atmosphere"):
        simulate(gtm, {"V": 100.0, "h": -1e5}, duration=1.0)


def test_every_refusal_is_an_upsetlab_error():
    # the hierarchy the CLI relies on: one line and exit code 2 for all of these
    assert issubclass(SpecFileError, UpsetlabError) and issubclass(InputError, UpsetlabError)


# -- the other command-line parsers: ranges, grids, orders ------------------------------------
@FAST
@given(st.text(max_size=20))
def test_grid_parser_gives_a_bounded_grid_or_an_input_error(text):
    from upsetlab.cli.envelope import parse_grid

    try:
        nx, ny = parse_grid(text)
    except InputError as exc:
        assert str(exc).startswith("--grid: ") and "\n" not in str(exc)
        return
    assert nx >= 3 and ny >= 3 and nx * ny <= 40000


@FAST
@given(st.integers(-5, 300), st.integers(-5, 300))
def test_grid_parser_bounds(nx, ny):
    from upsetlab.cli.envelope import parse_grid

    if nx >= 3 and ny >= 3 and nx * ny <= 40000:
        assert parse_grid(f"{nx}x{ny}") == (nx, ny)
    else:
        with pytest.raises(InputError, match="--grid"):
            parse_grid(f"{nx}x{ny}")


@FAST
@given(st.floats(-1e6, 1e6, allow_nan=False), st.floats(-1e6, 1e6, allow_nan=False))
def test_range_parser_with_units(a, b):
    from upsetlab.cli.common import quantity
    from upsetlab.cli.envelope import _pair

    assert _pair(f"{a!r}kt,{b!r}", "--x-range", quantity, "velocity") == (
        pytest.approx(a * 1852 / 3600 / 0.3048, rel=1e-15),
        b,
    )
    with pytest.raises(InputError, match="--x-range: .* is an angle"):
        _pair(f"{a!r}deg,{b!r}", "--x-range", quantity, "velocity")


@FAST
@given(st.text(max_size=30))
def test_range_parser_of_any_text(text):
    from upsetlab.cli.common import quantity
    from upsetlab.cli.envelope import _pair

    try:
        lo, hi = _pair(text, "--x-range", quantity, None)
    except InputError as exc:
        assert str(exc).startswith("--x-range") and "\n" not in str(exc)
        return
    assert math.isfinite(lo) and math.isfinite(hi)


@FAST
@given(
    st.dictionaries(
        st.from_regex(r"[a-z]{1,6}", fullmatch=True), st.integers(0, 12), min_size=1, max_size=4
    )
)
def test_orders_parser_round_trip_and_duplicates(orders):
    from upsetlab.cli.identify import _orders

    text = ",".join(f"{k}={v}" for k, v in orders.items())
    assert _orders(text) == orders
    k, v = next(iter(orders.items()))
    with pytest.raises(InputError, match=f"'{k}' is given twice"):
        _orders(f"{text},{k}={v}")


@FAST
@given(st.text(max_size=30))
def test_orders_parser_of_any_text(text):
    from upsetlab.cli.identify import _orders

    try:
        out = _orders(text)
    except InputError as exc:
        assert str(exc).startswith("--max-order") and "\n" not in str(exc)
        return
    assert isinstance(out, int) or all(isinstance(v, int) and v >= 0 for v in out.values())


@pytest.mark.parametrize("loader", I._LOADERS, ids=lambda c: c.__name__)
def test_every_loader_variant_is_hardened(loader, monkeypatch):
    # libyaml's event parser when installed, PyYAML's otherwise: the same hooks on both
    monkeypatch.setattr(I, "_Loader", loader)
    with pytest.raises(SpecFileError, match="nesting deeper"):
        I.load_yaml("[" * 500 + "]" * 500)
    with pytest.raises(SpecFileError, match="appears twice"):
        I.load_yaml("a: 1\na: 2\n")
    with pytest.raises(SpecFileError, match="is refused"):
        I.load_yaml("a: !!python/name:os.system\n")
    monkeypatch.setattr(I, "MAX_YAML_NODES", 1000)  # the budget itself, on a small document
    with pytest.raises(SpecFileError, match="more than 1000 values"):
        I.load_yaml("[" + "1," * 1000 + "1]")
    assert len(I.load_yaml("[" + "1," * 998 + "1]")) == 999
    assert I.load_yaml("a: [1, 2.5, x]\nb: {c: null}\n") == {"a": [1, 2.5, "x"], "b": {"c": None}}


def test_csv_with_a_repeated_header_or_ragged_rows_is_refused(tmp_path):
    from upsetlab.ident.data import load_data

    p = tmp_path / "d.csv"
    p.write_text("alpha,alpha,CZ\n1,2,3\n")
    with pytest.raises(InputError, match="column 'alpha' appears twice"):
        load_data(p)
    p.write_text("alpha,CZ\n1,2\n1,2,3,4\n")
    with pytest.raises(InputError, match="line 3 has 4 fields \\(expected 2"):
        load_data(p)


def test_stability_callable_of_the_wrong_size_is_refused():
    from upsetlab.continuation import continuation

    def F(y, mu):
        return [y[0] ** 2 + mu, y[1] - mu]

    for shape in [(2, 8), (3, 3), (4,)]:
        with pytest.raises(InputError, match=re.escape(f"returns shape {list(shape)}")):
            continuation(F, [1.0, -1.0], -1.0, (-2.0, 0.5),
                         stability=lambda y, mu, s=shape: np.zeros(s))  # fmt: skip
    with pytest.raises(InputError, match="options.scale"):
        continuation(F, [1.0, -1.0], -1.0, (-2.0, 0.5), options={"scale": [1.0, 2.0, 3.0]})


def test_scenario_and_controller_files_use_the_same_reader(tmp_path):
    from upsetlab.control.regulator import load_regulator
    from upsetlab.scenario.spec import Scenario

    fifo = tmp_path / "s.yaml"
    os.mkfifo(fifo)
    with pytest.raises(SpecFileError, match="scenario file: .* is a FIFO"):
        Scenario.load(fifo)
    deep = tmp_path / "deep.yaml"
    deep.write_text("[" * 1000 + "]" * 1000)
    with pytest.raises(SpecFileError, match="scenario file .*nesting deeper than 100"):
        Scenario.load(deep)
    with pytest.raises(InputError, match="controller file: .* is a FIFO"):
        load_regulator(fifo)


@pytest.mark.parametrize("value", ["100", b"100", True])
def test_motion_set_points_are_numbers_not_text(value):
    """The API takes numbers in internal units: text may carry another unit (knots), a bool is
    no speed; both are refused by name rather than converted."""
    from upsetlab.analysis.motions import level, turn

    with pytest.raises(InputError, match=r"^V: .* \(expected a number in internal units"):
        level(value)
    with pytest.raises(InputError, match=r"phi: .* is a "):  # bank is the regulated phi
        turn(100.0, bank=value)


# -- the second campaign (scripts/bad_inputs.py, ids api2.*, scenario.*, ...) ---------------------
@pytest.mark.parametrize("kw, match", [
    # once: TypeError / ValueError from dict() and float() deep in the trim
    ({"params": [1, 2]}, ("params", "[1, 2]", "not a mapping")),
    ({"params": {"mass": None}}, ("params mass", "None", "not a number")),
    ({"params": {"mass": np.array([1.0, 2.0])}}, ("params mass", "not a number")),
    ({"stuck": {"aileron": "5deg"}}, ("stuck aileron", "'5deg'", "not a number")),
    ({"stuck": (1, 2)}, ("stuck", "not a mapping")),
])  # fmt: skip
def test_params_and_stuck_of_the_wrong_type_are_input_errors(gtm, kw, match):
    import upsetlab as ul

    with pytest.raises(InputError) as err:
        ul.trim(gtm, ul.level(100.0, 0.0), **kw)
    for m in match:
        assert m in str(err.value)
    # a 0-d array is a number (what NumPy reductions return)
    assert I.check_number(np.array(2.5), "x") == 2.5


def test_a_model_that_is_not_compiled_is_named(gtm):
    import upsetlab as ul

    for call in (lambda: ul.trim(None, ul.level(100.0)),
                 lambda: ul.simulate("gtm", {"V": 100.0, "h": 1000.0}, duration=1.0),
                 lambda: ul.continue_trim(None, ul.level(100.0), "V", (60.0, 100.0))):  # fmt: skip
        with pytest.raises(InputError, match=r"^model: .* is not a CompiledModel \(expected"):
            call()
    with pytest.raises(InputError, match=r"^controls: \[1, 2\] is not a mapping"):
        ul.simulate(gtm, {"V": 100.0, "h": 1000.0}, [1, 2], duration=1.0)


@pytest.mark.parametrize("rng, match", [
    ((60.0, 80.0, 100.0), "has 3 values (expected two"),
    ("60,100", "is not a pair"),
    ((100.0, 60.0), "is not an interval"),
    ((60.0, float("nan")), "is not an interval"),
])  # fmt: skip
def test_continuation_range_must_be_a_pair(gtm, rng, match):
    import upsetlab as ul

    with pytest.raises(InputError, match=re.escape(match)) as err:
        ul.continue_trim(gtm, ul.level(100.0), "V", rng)
    assert str(err.value).startswith("mu_range: ")
    with pytest.raises(InputError, match=r"^parameter: None is not a name"):
        ul.continue_trim(gtm, ul.level(100.0), None, (60.0, 100.0))


def test_steady_motion_angles_beyond_90_deg_are_refused():
    import upsetlab as ul

    # sideslip 3 rad (172 deg: flying backwards) was accepted and trimmed
    with pytest.raises(InputError, match=r"^beta: 3 rad is beyond 90 deg \(expected \|beta\| <"):
        ul.sideslip(100.0, 3.0)
    with pytest.raises(InputError, match=r"^gamma: -1.6 rad is beyond 90 deg"):
        ul.climb(100.0, -1.6)
    assert ul.climb(100.0, -math.pi / 2).regulate["gamma"] == -math.pi / 2  # a vertical dive


def test_damage_fractions_are_in_0_1():
    # --set damage.rudder=2 once extrapolated the damage increments to twice the damage
    want = r"damage.rudder: 2 is outside .*damage fraction in \[0, 1\]"
    with pytest.raises(InputError, match=want):
        I.check_parameter("damage.rudder", 2.0)
    with pytest.raises(InputError, match="damage fraction"):
        I.check_parameter_range("damage.rudder", -0.5, 1.0)
    assert I.check_parameter("damage.rudder", 1.0) == 1.0


def test_linearize_vectors_of_the_wrong_size_say_what_is_expected(gtm):
    import upsetlab as ul

    with pytest.raises(InputError, match=r"x has 3 values \(expected 9, one per state"):
        ul.linearize(gtm, np.zeros(3), np.zeros(4))
    with pytest.raises(InputError, match=r"x is None \(expected the state and control vectors"):
        ul.linearize(gtm, None, None)


def test_regulator_design_entry_checks(gtm):
    import upsetlab as ul

    reg = {"V": 100.0, "gamma": 0.0, "psi_dot": 0.0, "beta": 0.0}
    with pytest.raises(InputError, match=r"^antiwindup_time: -1 \(expected a positive"):
        ul.design_regulator(gtm, reg, {"V": [90.0]}, antiwindup_time=-1)
    with pytest.raises(InputError, match=r"^schedule V: \[\] \(expected one or more finite"):
        ul.design_regulator(gtm, reg, {"V": []})
    with pytest.raises(InputError, match=r"^regulate: \[.V.\] is not a mapping"):
        ul.design_regulator(gtm, ["V"], {"V": [90.0]})


def test_dropped_rows_are_an_upsetlab_warning_and_lengths_name_the_target():
    import upsetlab as ul
    from upsetlab.errors import UpsetlabWarning

    a = np.linspace(0.0, 1.0, 50)
    z = 1.0 + 2.0 * a
    a[3] = np.inf  # once a UserWarning the CLI did not print: the row went silently
    with pytest.warns(UpsetlabWarning, match=r"dropped 1 of 50 rows .*\(in a\)"):
        res = ul.mof({"a": a, "z": z}, "z", ["a"], 1)
    assert res.n_points == 49
    with pytest.raises(InputError, match=r"^a: 50 values but the target 'z' has 40"):
        ul.mof({"a": a, "z": np.ones(40)}, "z", ["a"], 1)


def test_comparison_points_are_bounded_before_any_work():
    from upsetlab.bifurcation.fidelity import compare_models

    # 10^12 points once asked NumPy for 7 TiB (a MemoryError)
    with pytest.raises(InputError, match=r"^n_points: 1000000000000 is outside 1\.\.1000000"):
        compare_models("gtm", "gtm", n_points=10**12)


def test_store_path_that_is_a_folder_is_refused(tmp_path):
    from upsetlab.store import StoreError
    from upsetlab.store.engine import check_sqlite_file

    # once an IsADirectoryError from open()
    with pytest.raises(StoreError, match=r"is a folder \(expected an SQLite file\)"):
        check_sqlite_file(tmp_path)
    assert issubclass(StoreError, UpsetlabError)


def test_simulation_params_and_failure_names_of_the_wrong_type(gtm):
    import upsetlab as ul

    with pytest.raises(InputError, match=r"^params: \[1, 2\] is not a mapping"):
        ul.simulate(gtm, {"V": 100.0, "h": 1000.0}, duration=1.0, params=[1, 2])
    with pytest.raises(InputError, match=r"^params: key 1 is not a name"):
        ul.simulate(gtm, {"V": 100.0, "h": 1000.0}, duration=1.0, params={1: 2.0})
    # lost='rudder' was taken letter by letter: effectors 'r', 'u', 'd', ...
    with pytest.raises(InputError, match=r"^failure.lost: 'rudder' is not a list of names"):
        ul.Failure(lost="rudder")
    assert ul.Failure(lost=["rudder"]).lost == ("rudder",)
    with pytest.raises(InputError, match=r"^phi \(bank\): 1e\+308 rad is beyond 180 deg"):
        ul.turn(100.0, bank=1e308)
