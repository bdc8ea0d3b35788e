"""A scenario as the case function of a sweep: vary any field, return the metrics.

Sweep variables name fields of the scenario by their path, with list items by index:
``initial.trim.V``, ``aircraft.set.xcg``, ``timeline.0.at``, ``timeline.0.stuck.aileron``,
``end.duration``. Two aliases name the first failure event (the first timeline event that is
neither a pilot command nor a controller event): ``failure.time`` (its ``at``) and
``failure.position`` (the position of its one stuck effector). Each case is validated as a
whole scenario before it runs.
"""

from __future__ import annotations

import copy
from typing import Any

from upsetlab.errors import InputError
from upsetlab.scenario.spec import Scenario


def _failure_index(data: dict[str, Any]) -> int:
    from upsetlab.scenario.spec import FAILURE_ACTIONS

    for i, ev in enumerate(data.get("timeline", [])):
        if any(k in ev for k in FAILURE_ACTIONS):
            return i
    raise InputError("failure.*: the scenario's timeline has no failure event")


def resolve_path(data: dict[str, Any], name: str) -> list[str | int]:
    """The key path of a sweep variable in the scenario data (aliases expanded)."""
    if name == "failure.time":
        return ["timeline", _failure_index(data), "at"]
    if name == "failure.position":
        i = _failure_index(data)
        stuck = data["timeline"][i].get("stuck")
        if not isinstance(stuck, dict) or len(stuck) != 1:
            raise InputError("failure.position: the first failure event is not one stuck effector")
        return ["timeline", i, "stuck", next(iter(stuck))]
    path: list[str | int] = []
    node: Any = data
    for part in name.split("."):
        if isinstance(node, list):
            if not part.isdigit() or int(part) >= len(node):
                raise InputError(f"sweep variable {name!r}: {part!r} is not an item of the list "
                                 f"(0..{len(node) - 1})")  # fmt: skip
            key: str | int = int(part)
        elif isinstance(node, dict):
            key = part
        else:
            raise InputError(f"sweep variable {name!r}: {part!r} is below a value, not a field")
        node = node[key] if isinstance(node, list) or key in node else {}
        path.append(key)
    return path


def _get_path(data: Any, path: list[str | int], default: Any) -> Any:
    node = data
    for key in path:
        if isinstance(node, dict) and key in node:
            node = node[key]
        elif isinstance(node, list) and isinstance(key, int) and key < len(node):
            node = node[key]
        else:
            return default
    return node


def set_path(data: dict[str, Any], path: list[str | int], value: Any) -> None:
    node: Any = data
    for key in path[:-1]:
        if isinstance(node, dict):
            node = node.setdefault(key, {})
        else:
            node = node[key]
    node[path[-1]] = value


class ScenarioCase:
    """Case function of a sweep over a scenario (picklable, for Dask workers)."""

    def __init__(self, scenario: Scenario, names: list[str], controllers=None) -> None:
        self.controllers = dict(controllers or {})  # regulators named by ``store:`` ids
        self.data = scenario.to_dict()
        self.paths = {n: resolve_path(self.data, n) for n in names}
        # one check up front: every varied path is a field of a scenario (a path that does
        # not exist yet gets a number, as most varied fields take), with a value of its kind
        probe = copy.deepcopy(self.data)
        for path in self.paths.values():
            set_path(probe, path, _get_path(self.data, path, 0.0))
        Scenario.from_dict(probe, source="sweep variables")

    def scenario(self, values: dict[str, Any], seed: int) -> Scenario:
        """The scenario of one case."""
        data = copy.deepcopy(self.data)
        for n, v in values.items():
            set_path(data, self.paths[n], v)
        data["seed"] = int(seed)
        return Scenario.from_dict(data, source="case")

    def __call__(self, values: dict[str, Any], seed: int) -> dict[str, Any]:
        from upsetlab.scenario import engage
        from upsetlab.scenario.runner import run_scenario

        was = engage.COMPILED_OUTPUTS["on"]
        engage.COMPILED_OUTPUTS["on"] = True  # a sweep: closed-loop outputs by compiled C
        try:
            res = run_scenario(self.scenario(values, seed), controllers=self.controllers)
        finally:
            engage.COMPILED_OUTPUTS["on"] = was
        row = res.metrics.to_row()
        row["stop_reason"] = res.stop_reason
        row["success"] = res.success
        return row


__all__ = ["ScenarioCase", "resolve_path"]
