"""The wizard's draft without a browser: polynomial text, every error at its field, units."""

from __future__ import annotations

import math

import pytest

from upsetlab.errors import InputError
from upsetlab.ui.draft import ModelDraft, format_terms, parse_terms, split_path


def test_polynomial_text_is_parsed_not_evaluated_and_round_trips():
    terms = parse_terms("0.02\n-3.1 alpha\n0.5*alpha^2*elevator  # a comment\n\n1e-3 beta*beta")
    assert terms == [
        {"coefficient": 0.02, "powers": {}},
        {"coefficient": -3.1, "powers": {"alpha": 1}},
        {"coefficient": 0.5, "powers": {"alpha": 2, "elevator": 1}},
        {"coefficient": 0.001, "powers": {"beta": 2}},  # repeated factors add exponents
    ]
    assert parse_terms(format_terms(terms)) == terms
    for bad in ("__import__('os')", "2 alpha^-1", "alpha", "1 alpha^1.5", "nan alpha"):
        with pytest.raises(InputError, match="CX: line 1"):
            parse_terms(bad, "CX")


def test_every_error_of_every_step_at_its_field():
    d = ModelDraft()
    assert d.errors() == []  # the starting draft is a valid spec
    d.set("mass.mass", -1.0)
    d.set("mass.inertia.Ixz", 5.0)
    d.set("geometry.b", None)  # emptied field
    d.set("effectors[1].min", 40.0)  # degrees, above max 25
    d.set("effectors[2].name", "elevator")
    by_path = {e.path: (e.step, e.message) for e in d.errors()}
    assert by_path["mass.mass"] == ("mass", "Input should be greater than 0 (got -1.0)")
    assert by_path["mass.inertia"][0] == "mass"
    assert "not positive definite" in by_path["mass.inertia"][1]
    assert by_path["geometry.b"] == ("geometry", "Field required")
    # checked in the units typed (degrees), so the message shows the numbers as entered
    assert by_path["effectors[1]"] == ("effectors", "limits [40.0, 25.0] are empty "
                                                    "(expected min < max)")  # fmt: skip
    assert by_path["effectors[2].name"] == ("effectors", "'elevator' is used twice")
    assert {e.step for e in d.errors("mass")} == {"mass"}


def test_cross_checks_after_the_parts_pass():
    d = ModelDraft()
    d.set("engines[0].thrust.control", "elevator")
    (e,) = d.errors()
    assert e.path == "engines[0].thrust.control" and e.step == "engines"
    assert "has unit 'angle', a direct thrust model needs unit 'force'" in e.message


def test_saved_spec_is_in_internal_units():
    d = ModelDraft()
    d.add_component("Cm", {"kind": "polynomial",
                           "terms": parse_terms("-0.02 alpha\n0.001 alpha^2")})  # fmt: skip
    spec = d.spec()
    assert spec.effector("elevator").max == pytest.approx(math.radians(30.0), rel=1e-15)
    (comp,) = spec.aerodynamics.coefficients["Cm"]
    k = math.degrees(1.0)
    assert [t.coefficient for t in comp.terms] == pytest.approx([-0.02 * k, 0.001 * k**2])
    assert split_path("a.b[3].c") == ["a", "b", 3, "c"]
