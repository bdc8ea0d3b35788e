"""The main job (``upsetlab demo``): the GTM in level flight through the stall and back.

The counterpart of the paper's Figures 2 and 3: trim at 100 ft/s at sea level, continue the
level-flight trims in airspeed down to the end of the equilibrium branch (the stall fold) and
back along the other branch, with the paper's method and with pseudo-arclength; print the
trim, the special points with their control-bifurcation diagnosis and the limits reached;
write elevator/alpha and pitch/thrust against airspeed.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any


def run_demo(
    model: str = "gtm",
    out: Path | str = "upsetlab-demo",
    json_out: bool = False,
    v_start: float = 100.0,
    v_range: tuple[float, float] = (40.0, 100.0),
    results: list | None = None,
) -> dict:
    """Run the demo; returns its summary (printed as text, or as JSON with ``json_out``).

    ``results``, when given, receives the result objects (the trim, the arclength branch and,
    when it ran, the Kwatny-Chang branch), e.g. for saving them in the store.
    """
    from rich.console import Console
    from rich.table import Table

    from upsetlab.analysis.motions import level
    from upsetlab.analysis.trim import trim
    from upsetlab.bifurcation.trim_branch import continue_trim
    from upsetlab.catalog import load_model

    t0 = time.perf_counter()
    console = Console()
    cm = load_model(model)
    motion = level(v_start, 0.0)
    tr = trim(cm, motion)
    opts = {"ds_max": 0.05}  # about a hundred points: smooth curves in the plots
    arc = continue_trim(cm, motion, "V", v_range, method="arclength", direction=-1, options=opts)
    kc = None
    try:
        kc = continue_trim(
            cm, motion, "V", v_range, method="kwatny-chang", direction=-1, options=opts
        )
    except Exception as exc:  # noqa: BLE001 - the demo reports, it does not crash
        console.print(f"[yellow]kwatny-chang run failed: {exc}[/yellow]")
    if results is not None:
        results += [tr, arc] + ([kc] if kc is not None else [])
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    f2 = arc.plot(
        ["elevator", "alpha"],
        path=str(out / f"{cm.name}_level_elevator_alpha.png"),
        title=f"{cm.name}: level flight, continuation in V (cf. paper Fig. 2)",
    )
    f3 = arc.plot(
        ["theta", "thrust"] if "thrust" in arc.outputs else ["theta"],
        path=str(out / f"{cm.name}_level_theta_thrust.png"),
        title=f"{cm.name}: level flight, continuation in V (cf. paper Fig. 3)",
    )
    paths += [
        str(out / f"{cm.name}_level_elevator_alpha.png"),
        str(out / f"{cm.name}_level_theta_thrust.png"),
    ]
    import matplotlib.pyplot as plt

    plt.close(f2)
    plt.close(f3)
    agreement = _agreement(arc, kc)
    summary: dict[str, Any] = {
        "model": cm.name,
        "trim": tr.to_dict(),
        "branch": {
            "points": len(arc),
            "stop_reason": arc.stop_reason,
            "special_points": [sp.to_dict() for sp in arc.special_points],
        },
        "kwatny_chang": None
        if kc is None
        else {
            "points": len(kc),
            "stop_reason": kc.stop_reason,
            "special_points": [sp.to_dict() for sp in kc.special_points],
        },
        "agreement": agreement,
        "plots": paths,
        "seconds": time.perf_counter() - t0,
    }
    if json_out:
        from upsetlab.results import to_json

        print(to_json(summary))
        return summary
    console.print(f"[bold]upsetlab demo[/bold]: {cm.spec.description or cm.name}")
    t = Table(title=f"level trim at V = {v_start:g} ft/s, sea level ({tr.message})")
    t.add_column("variable")
    t.add_column("value", justify="right")
    for k in ("alpha", "theta", "phi", "beta"):
        v = tr.outputs.get(k, tr.state.get(k))
        t.add_row(f"{k} (rad)", f"{v:.6f}")
    for k, v in tr.controls.items():
        e = cm.spec.effector(k)
        t.add_row(
            f"{k} ({'rad' if e.unit == 'angle' else 'lbf' if e.unit == 'force' else '-'})",
            f"{v:.6f}",
        )
    console.print(t)
    console.print(
        "paper (NASA polysim model): theta = alpha = 0.149134 rad, T = 3.95663 lbf, "
        "elevator -0.0951322 rad (see docs/bifurcation.md for why ours differs)"
    )
    from upsetlab.viz.report import print_branch

    print_branch(arc, console)
    reached = sorted(
        {
            sp.info["effector"] + " " + sp.info["bound"]
            for sp in arc.special_points
            if sp.kind == "actuator-limit"
        }
    )
    console.print("limits reached: " + (", ".join(reached) or "none"))
    if agreement:
        console.print(
            "paper's method vs pseudo-arclength: "
            + "; ".join(
                f"{k} at V = {v['arclength']:.10g} / {v['kwatny-chang']:.10g} "
                f"(diff {v['diff']:.1e})"
                for k, v in agreement.items()
            )
        )
    console.print("plots: " + ", ".join(paths))
    console.print(f"done in {summary['seconds']:.1f} s")
    return summary


def _agreement(arc, kc) -> dict[str, dict[str, float]]:
    """Folds located by both methods, matched in order."""
    if kc is None:
        return {}
    fa = [sp.mu for sp in arc.special_points if sp.kind == "fold"]
    fk = [sp.mu for sp in kc.special_points if sp.kind == "fold"]
    out = {}
    for i, (a, k) in enumerate(zip(fa, fk, strict=False)):
        out[f"fold {i + 1}"] = {"arclength": a, "kwatny-chang": k, "diff": abs(a - k)}
    return out


__all__ = ["run_demo"]
