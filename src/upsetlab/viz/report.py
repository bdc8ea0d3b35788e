"""Text reports of results for a terminal (rich tables): shared by the CLI and the demo."""

from __future__ import annotations

import math


def print_branch(branch, console=None) -> None:
    """Special points, limits reached and the stop reason, as tables.

    Parameters
    ----------
    branch
        A trim branch (:func:`upsetlab.bifurcation.trim_branch.continue_trim`).
    console
        A rich console (default: a new one on stdout).
    """
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    console = console or Console()
    t = Table(title=f"special points ({branch.parameter})")
    for col in ("kind", branch.parameter, "alpha deg", "stable", "details"):
        t.add_column(col)
    for sp in branch.special_points:
        details = ""
        if sp.kind == "actuator-limit":
            details = f"{sp.info['effector']} reaches its {sp.info['bound']} limit"
        elif sp.kind == "validity-limit":
            details = (
                f"{sp.info['variable']} leaves the aerodynamic model's identified range "
                f"({math.degrees(sp.info['limit']):.1f} deg): beyond it the model extrapolates"
            )
        elif sp.kind == "hopf":
            details = hopf_text(sp.info)
        elif sp.kind == "stability-change":
            details = "not a located Hopf point: " + str(sp.info.get("message", ""))
        elif sp.diagnosis:
            details = sp.diagnosis["summary"]
        if sp.info.get("outside_validity") and sp.kind != "validity-limit":
            details = "(outside the model's identified range) " + details
        details = escape(details)  # diagnosis text has [brackets]: not rich markup
        t.add_row(
            sp.kind,
            f"{sp.mu:.6g}",
            f"{math.degrees(sp.outputs['alpha']):.3f}",
            "yes" if sp.stable else "no",
            details,
        )
    console.print(t)
    n = len(branch)
    status = getattr(branch, "status", None)
    code = "" if status is None else f" (status {int(status)})"
    console.print(
        f"{n} points, {int(branch.stable.sum())} open-loop stable, "
        f"{int(branch.within_limits.sum())} within effector limits; "
        f"stop{code}: {branch.stop_reason}; {branch.time * 1e3:.0f} ms"
    )


def hopf_text(info) -> str:
    """One line on a located Hopf point: frequency, period, l1 and what it means."""
    om = info.get("omega", float("nan"))
    text = f"omega {om:.4g} rad/s (period {2 * math.pi / om:.3g} s)"
    l1 = info.get("l1")
    crit = info.get("criticality")
    if l1 is None:
        return text + "; l1 not computed" + (f" ({info['l1_note']})" if "l1_note" in info else "")
    if crit == "supercritical":
        meaning = "soft: a small stable cycle grows from the trim as it loses stability"
    elif crit == "subcritical":
        meaning = "hard: an unstable cycle surrounds the stable trim; past it, divergence"
    else:
        meaning = "degenerate (l1 = 0: a Bautin point)"
    return f"{text}; l1 {l1:+.3g}, {crit} ({meaning})"


__all__ = ["hopf_text", "print_branch"]
