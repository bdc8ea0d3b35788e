"""The ``sigmoid`` aerodynamic component kind."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field


class SigmoidComponent(BaseModel):
    """``amplitude / (1 + exp(-(x - center) / width))`` of one aerodynamic input ``x``."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    kind: Literal["sigmoid"] = "sigmoid"
    name: str = ""
    input: str = Field(min_length=1)
    center: Annotated[float, Field(allow_inf_nan=False)]
    width: Annotated[float, Field(gt=0, allow_inf_nan=False)]
    amplitude: Annotated[float, Field(allow_inf_nan=False)]

    def input_names(self) -> set[str]:
        return {self.input}

    def evaluate(self, ops, env: dict[str, Any]):
        z = (env[self.input] - self.center) / self.width
        return self.amplitude / (1.0 + ops.exp(-z))

    def converted(self, k: dict[str, float]) -> SigmoidComponent:
        f = k.get(self.input, 1.0)
        return self.model_copy(update={"center": self.center * f, "width": self.width * abs(f)})
