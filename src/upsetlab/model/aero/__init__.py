"""Aerodynamic model components (polynomial, table, ...) and the registry of their kinds.

``Component`` is the discriminated union of every kind a spec file may use; ``COMPONENT_KINDS``
maps each ``kind`` string to its class. A new kind is a class with ``input_names()``,
``evaluate(ops, env)`` and ``converted(k)``, added to both.
"""

from typing import Annotated

from pydantic import Field

from upsetlab.model.aero.blended import BlendedPolynomialComponent
from upsetlab.model.aero.components import Monomial, PolynomialComponent, TableComponent
from upsetlab.model.aero.expression import ExpressionComponent

Component = Annotated[
    PolynomialComponent | TableComponent | BlendedPolynomialComponent | ExpressionComponent,
    Field(discriminator="kind"),
]

COMPONENT_KINDS: dict[str, type] = {
    "polynomial": PolynomialComponent,
    "table": TableComponent,
    "blended": BlendedPolynomialComponent,
    "expression": ExpressionComponent,
}

__all__ = [
    "COMPONENT_KINDS", "Component", "ExpressionComponent", "Monomial", "PolynomialComponent",
    "TableComponent",
]  # fmt: skip
