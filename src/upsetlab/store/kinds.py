"""The result kinds of upsetlab's analyses, registered with the store.

Kind: class (fields not stored: live objects, loaded as None)

* ``trim``: :class:`upsetlab.analysis.trim.TrimResult` (``model``, ``equilibrium``)
* ``linear``: :class:`upsetlab.analysis.linear.LinearModel`
* ``lpv``: :class:`upsetlab.analysis.lpv.LPVFamily`
* ``branch``: :class:`upsetlab.continuation.branch.Branch` (``problem``, ``options``)
* ``trim_branch``: :class:`upsetlab.bifurcation.trim_branch.TrimBranch` (with its Branch)
* ``envelope``: :class:`upsetlab.bifurcation.envelope.api.Envelope`
* ``mof``, ``mof_blended``: :class:`upsetlab.ident.mof.MOFResult`,
  :class:`upsetlab.ident.blended.BlendedMOFResult`
* ``simulation``: :class:`upsetlab.sim.simulate.SimulationResult` (``outputs_fn``; the
  outputs are computed once and stored)
* ``scenario_run``: :class:`upsetlab.scenario.runner.ScenarioResult`
* ``sweep``: :class:`upsetlab.scenario.sweep.SweepResult` (its Sweep and its table)
* ``regulator``: :class:`upsetlab.control.regulator.ScheduledRegulator` (its schedule splines
  rebuilt by ``__post_init__`` from the stored design points)
* ``closed_loop_equilibrium``, ``closed_loop_branch``, ``schedule_report``,
  ``closed_loop_envelope``: the closed-loop analyses of :mod:`upsetlab.control`
* ``fidelity``: :class:`upsetlab.bifurcation.fidelity.FidelityReport` (``upsetlab compare``:
  coefficient errors, trims and eigenvalues, special points, with both branches)
* ``table``: :class:`pandas.DataFrame` (any table)

Aircraft specifications are not results: they go to the models table
(:meth:`upsetlab.store.Store.save_model`).
"""

from __future__ import annotations

from typing import Any

from upsetlab.store.codec import dataclass_fields
from upsetlab.store.registry import Description, register_kind, register_type

# nothing of the analyses is imported here: classes are named by path, imported on first use
register_type("steady_motion", "upsetlab.analysis.motions:SteadyMotion")
register_type("special_point", "upsetlab.continuation.branch:SpecialPoint")
register_type("trim_special_point", "upsetlab.bifurcation.trim_branch:TrimSpecialPoint")


def _motion(m: Any) -> dict[str, Any]:
    return m.to_dict() if hasattr(m, "to_dict") else dict(m or {})


register_kind(
    "trim",
    "upsetlab.analysis.trim:TrimResult",
    drop=("model", "equilibrium"),
    describe=lambda r: Description(
        r.model_name, {"motion": _motion(r.motion)}, {"method": r.method}
    ),
)
register_kind(
    "linear",
    "upsetlab.analysis.linear:LinearModel",
    describe=lambda r: Description(
        r.model_name or None, {"outputs": list(r.outputs), "airspeed": float(r.airspeed)}, {}
    ),
)
register_kind(
    "lpv",
    "upsetlab.analysis.lpv:LPVFamily",
    describe=lambda r: Description(
        r.model_name or None, {"schedule": list(r.schedule), "points": int(len(r))}, {}
    ),
)
register_kind(
    "branch",
    "upsetlab.continuation.branch:Branch",
    drop=("problem", "options"),
    describe=lambda r: Description(None, {"points": len(r)}, {"method": r.method}),
)
register_kind(
    "trim_branch",
    "upsetlab.bifurcation.trim_branch:TrimBranch",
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
    "upsetlab.bifurcation.envelope.api:Envelope",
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
    "upsetlab.ident.mof:MOFResult",
    describe=lambda r: Description(
        None,
        {"target": r.target, "inputs": list(r.inputs), "n_points": int(r.n_points)},
        {"method": r.method, "penalty": r.penalty},
    ),
)
register_kind(
    "mof_blended",
    "upsetlab.ident.blended:BlendedMOFResult",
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


def _sim_fields(r: Any) -> dict[str, Any]:
    out = dataclass_fields(r, ("outputs_fn", "_channels"))
    out["_channels"] = r.channels  # outputs computed once, stored with the states
    return out


register_kind(
    "simulation",
    "upsetlab.sim.simulate:SimulationResult",
    encode=_sim_fields,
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
# scenarios (upsetlab.scenario): a run with its metrics, and a sweep's table
register_type("recovery_metrics", "upsetlab.scenario.metrics:RecoveryMetrics")
register_type("recovery_criterion", "upsetlab.scenario.metrics:RecoveryCriterion")
register_type("pass_criteria", "upsetlab.scenario.metrics:PassCriteria")
register_type("sweep_definition", "upsetlab.scenario.sweep:Sweep")
register_kind(
    "scenario_run",
    "upsetlab.scenario.runner:ScenarioResult",
    describe=lambda r: Description(
        r.model,
        {
            "scenario": r.name,
            "scenario_hash": r.scenario_hash,
            "t_end": float(r.time[-1]) if r.time.size else None,
        },
        {},
    ),  # fmt: skip
)
register_kind(
    "sweep",
    "upsetlab.scenario.sweep:SweepResult",
    describe=lambda r: Description(
        None,
        {"sweep": r.sweep.to_dict(), "sweep_hash": r.sweep_hash, "cases": int(len(r.table))},
        {"scheduler": r.scheduler, "n_workers": int(r.n_workers)},
    ),
)
# recovery control (upsetlab.control): the regulator as data and the closed-loop analyses
register_type("failure", "upsetlab.control.failure:Failure")
register_kind(
    "regulator",
    "upsetlab.control.regulator:ScheduledRegulator",
    post_init=True,  # rebuilds the splines of the schedule from the stored design points
    describe=lambda r: Description(
        r.model,
        {
            "regulated": list(r.regulated),
            "setpoints": dict(r.setpoints),
            "schedule": r.schedule_variable,
            "w": [float(v) for v in r.w],
            "failure": r.failure.to_dict(),
        },
        {"method": r.method, "weights": r.weights},
    ),  # fmt: skip
)
register_kind(
    "closed_loop_equilibrium",
    "upsetlab.control.closed_loop:ClosedLoopEquilibrium",
    describe=lambda r: Description(None, {"references": dict(r.references)}, {}),
)
register_kind(
    "closed_loop_branch",
    "upsetlab.control.analysis:ClosedLoopBranch",
    describe=lambda r: Description(
        None,
        {
            "parameter": r.parameter,
            "mu_start": float(r.mu[0]) if r.mu.size else None,
            "mu_end": float(r.mu[-1]) if r.mu.size else None,
        },
        {},
    ),  # fmt: skip
)
register_kind(
    "schedule_report",
    "upsetlab.control.analysis:ScheduleReport",
    describe=lambda r: Description(None, {"variable": r.variable}, {}),
)
register_kind(
    "closed_loop_envelope",
    "upsetlab.control.analysis:ClosedLoopEnvelope",
    describe=lambda r: Description(None, {"x": r.x_name, "y": r.y_name}, {}),
)
# fidelity of one model against another (upsetlab compare)
register_type("coefficient_errors", "upsetlab.ident.fidelity:CoefficientErrors")
register_type("trim_comparison", "upsetlab.ident.fidelity:TrimComparison")
register_type("branch_comparison", "upsetlab.bifurcation.fidelity:BranchComparison")
register_kind(
    "fidelity",
    "upsetlab.bifurcation.fidelity:FidelityReport",
    describe=lambda r: Description(
        r.model_a,
        {
            "reference": r.model_b,
            "points": int(r.coefficients.n_points),
            "trims": len(r.trims.rows),
            "branch": r.branch is not None,
        },
        {},
    ),  # fmt: skip
)
register_kind(
    "table",
    "pandas:DataFrame",
    encode=lambda df: {"table": df},
    decode=lambda v: v["table"],
    describe=lambda df: Description(None, {"rows": int(len(df))}, {}),
)
