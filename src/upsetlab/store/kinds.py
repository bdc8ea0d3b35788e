"""The result kinds of upsetlab's analyses, registered with the store.

=============== ======================================================= ====================
kind            class                                                   dropped (live objects)
=============== ======================================================= ====================
``trim``        :class:`upsetlab.analysis.trim.TrimResult`              ``model``, ``equilibrium``
``linear``      :class:`upsetlab.analysis.linear.LinearModel`           -
``lpv``         :class:`upsetlab.analysis.lpv.LPVFamily`                -
``branch``      :class:`upsetlab.continuation.branch.Branch`            ``problem``, ``options``
``trim_branch`` :class:`upsetlab.bifurcation.trim_branch.TrimBranch`    (its ``branch``'s)
``envelope``    :class:`upsetlab.bifurcation.envelope.api.Envelope`     -
``mof``         :class:`upsetlab.ident.mof.MOFResult`                   -
``mof_blended`` :class:`upsetlab.ident.blended.BlendedMOFResult`        -
``simulation``  :class:`upsetlab.sim.simulate.SimulationResult`         ``outputs_fn``
``table``       :class:`pandas.DataFrame` (sweeps, any table)           -
=============== ======================================================= ====================

Aircraft specifications are not results: they go to the models table
(:meth:`upsetlab.store.Store.save_model`).
"""

from __future__ import annotations

from typing import Any

from upsetlab.analysis.linear import LinearModel
from upsetlab.analysis.lpv import LPVFamily
from upsetlab.analysis.motions import SteadyMotion
from upsetlab.analysis.trim import TrimResult
from upsetlab.bifurcation.envelope.api import Envelope
from upsetlab.bifurcation.trim_branch import TrimBranch, TrimSpecialPoint
from upsetlab.continuation.branch import Branch, SpecialPoint
from upsetlab.ident.blended import BlendedMOFResult
from upsetlab.ident.mof import MOFResult
from upsetlab.sim.simulate import SimulationResult
from upsetlab.store.codec import dataclass_fields, dataclass_from
from upsetlab.store.registry import Description, register_kind, register_type

register_type("steady_motion", SteadyMotion)
register_type("special_point", SpecialPoint)
register_type("trim_special_point", TrimSpecialPoint)


def _motion(m: Any) -> dict[str, Any]:
    return m.to_dict() if isinstance(m, SteadyMotion) else dict(m or {})


register_kind(
    "trim",
    TrimResult,
    drop=("model", "equilibrium"),
    describe=lambda r: Description(
        r.model_name, {"motion": _motion(r.motion)}, {"method": r.method}
    ),
)
register_kind(
    "linear",
    LinearModel,
    describe=lambda r: Description(
        r.model_name or None, {"outputs": list(r.outputs), "airspeed": float(r.airspeed)}, {}
    ),
)
register_kind(
    "lpv",
    LPVFamily,
    describe=lambda r: Description(
        r.model_name or None, {"schedule": list(r.schedule), "points": int(len(r))}, {}
    ),
)
register_kind(
    "branch",
    Branch,
    drop=("problem", "options"),
    describe=lambda r: Description(None, {"points": len(r)}, {"method": r.method}),
)
register_kind(
    "trim_branch",
    TrimBranch,
    describe=lambda r: Description(
        r.model,
        {
            "parameter": r.parameter,
            "motion": _motion(r.motion),
            "mu_start": float(r.mu[0]) if len(r) else None,
            "mu_end": float(r.mu[-1]) if len(r) else None,
        },
        {"method": r.method},
    ),  # fmt: skip
)
register_kind(
    "envelope",
    Envelope,
    describe=lambda r: Description(
        r.model,
        {
            "x": r.x,
            "y": r.y,
            "x_range": list(r.x_range),
            "y_range": list(r.y_range),
            "motion": r.motion,
            "stuck": dict(r.stuck),
        },
        {"stability": r.stability, "method": r.method},
    ),  # fmt: skip
)
register_kind(
    "mof",
    MOFResult,
    describe=lambda r: Description(
        None,
        {"target": r.target, "inputs": list(r.inputs), "n_points": int(r.n_points)},
        {"method": r.method, "penalty": r.penalty},
    ),
)
register_kind(
    "mof_blended",
    BlendedMOFResult,
    describe=lambda r: Description(
        None,
        {
            "target": r.target,
            "inputs": list(r.inputs),
            "blend_input": r.blend_input,
            "n_points": int(r.n_points),
        },
        {"joint_refit": bool(r.joint_refit)},
    ),  # fmt: skip
)


def _sim_fields(r: SimulationResult) -> dict[str, Any]:
    out = dataclass_fields(r, ("outputs_fn", "_channels"))
    out["_channels"] = r.channels  # outputs computed once, stored with the states
    return out


register_kind(
    "simulation",
    SimulationResult,
    encode=_sim_fields,
    decode=lambda v: dataclass_from(SimulationResult, v),
    describe=lambda r: Description(
        r.model,
        {
            "t_start": float(r.time[0]) if r.time.size else None,
            "t_end": float(r.time[-1]) if r.time.size else None,
            "samples": int(r.time.size),
        },
        {"method": r.method},
    ),  # fmt: skip
)


def _register_table() -> None:
    import pandas as pd

    register_kind(
        "table",
        pd.DataFrame,
        encode=lambda df: {"table": df},
        decode=lambda v: v["table"],
        describe=lambda df: Description(None, {"rows": int(len(df))}, {}),
    )


_register_table()
