"""Regenerate the shipped polynomial models ``gtm`` and ``f16`` from the reference tables.

    python scripts/build_models.py            # both
    python scripts/build_models.py gtm        # one

Each coefficient of the table model (``gtm-tables`` from NASA GTM DesignSim, ``f16-tables``
from Stevens & Lewis) is identified as a sum of smooth components,

    C = S(alpha, beta) + sum_e D_e(alpha, beta, e) + sum_r R_r(alpha, r)

with ``S`` the static part, ``D_e`` the increment of effector ``e`` (every term contains
``e``) and ``R_r`` the increment of each non-dimensional rate (every term contains the rate).
The table models are exactly additive in these parts, so each part is fitted separately to
the table model sampled densely on a grid (the tables are piecewise linear: dense samples are
the table) and checked on independent random points.

Term selection is multivariate orthogonal functions (``upsetlab.ident.mof``, forward
selection with stepwise refinement). Tables carry no noise, so the predicted-squared-error
stop would keep adding terms; instead each part gets an error budget (``budget_percent`` of
the rms of the whole coefficient over the validity box) and receives the fewest terms that
meet it. A part whose share of the coefficient is below its budget is dropped.

Parts whose alpha dependence a single polynomial of moderate order cannot follow (stall) are
identified on overlapping alpha subspaces and blended with normalized Gaussian weights (the
paper's description of NASA's GTM model). To keep them well-conditioned:

* each piece is selected and fitted in the centred variable ``alpha - c_i`` (order <= 3),
  then expanded exactly to the raw powers the component format stores (the expansion about
  ``|c_i| < 1`` rad cannot blow the coefficients up);
* the pieces are fitted locally, then refitted jointly by least squares regularized towards
  the local fits (overlapping Gaussian-weighted bases are nearly collinear, and an
  unregularized joint fit returns large cancelling coefficients).

The fit error of each whole coefficient (rms error as % of the rms coefficient, 20,000
random points of the validity box with every input varied) and the conditioning (the largest
ratio sum|terms| / rms of the coefficient; rounding noise is about 1e-16 times it) are written
into the file header and printed.
"""

from __future__ import annotations

import dataclasses
import math
import sys
import textwrap
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from upsetlab.model.aero import BlendedPolynomialComponent, Monomial, PolynomialComponent
from upsetlab.model.aero.components import SATURATION_MARGIN
from upsetlab.model.backend import NUMPY
from upsetlab.model.spec import COEFFICIENTS, FLIGHT_INPUTS, AircraftSpec

OUT = Path(__file__).resolve().parents[1] / "src" / "upsetlab" / "model" / "builtin"
D = math.pi / 180.0
N_CHECK = 20000
SEED = 20261212


@dataclass
class Plan:
    """What to identify for one aircraft."""

    name: str
    loader: str
    description: str
    alpha: tuple[float, float]  # rad
    beta: tuple[float, float]  # rad
    rates: dict[str, tuple[float, float]]
    blend_centers: list[float]  # rad
    budget_percent: float = 1.8  # rms error allowed per part, % of the coefficient's rms
    static_alpha_order: int = 7  # plain polynomials
    static_beta_order: int = 4
    piece_alpha_order: int = 3  # blended pieces (in alpha - c_i)
    max_terms: int = 30  # per plain polynomial
    max_piece_terms: int = 12  # per blended piece
    ridge: float = 1e-9  # joint refit of blended pieces (unit-norm columns)
    budgets: dict[str, float] = field(default_factory=dict)  # "CX.aileron": percent override
    effector_ranges: dict[str, tuple[float, float]] = field(default_factory=dict)  # rad
    effector_orders: dict[str, int] = field(default_factory=dict)  # max exponent (default 3)
    effector_beta_order: int = 3  # beta exponent in the surface increments
    effector_beta_orders: dict[str, int] = field(default_factory=dict)  # per surface
    rate_order: int = 3  # exponent of the rate in the rate increments (1: linear tables)
    # the rate parts' training grid also holds the table's rate breakpoints and midpoints (a
    # 21-point grid over the box misses the GTM's bends at +-0.009, where trims sit)
    rate_breakpoint_grid: bool = False
    piece_terms: dict[str, int] = field(default_factory=dict)  # "CY.aileron": cap per piece
    force_blend: tuple[str, ...] = ()  # coefficients whose parts are always blended
    # trims and small-perturbation dynamics live near beta = 0: weight there (least squares
    # weight 1 + beta_weight * exp(-(beta / beta_width)^2 / 2))
    beta_weight: float = 0.0
    beta_width: float = 5 * D
    effector_weights: dict[str, tuple[float, float]] = field(default_factory=dict)  # k, width
    # fit the relative error of a coefficient where it is small (drag at low alpha decides the
    # thrust of fast trims): weight 1 / (|C_static(alpha, beta)| + floor)^2
    relative_floor: dict[str, float] = field(default_factory=dict)
    # surfaces whose increments are blended in alpha AND in the deflection: centres (rad) at
    # the middle of the table's deflection segments, width = blend2_width * spacing
    blend2: dict[str, list[float]] = field(default_factory=dict)
    blend2_width: float = 0.3
    blend_width: float = 0.5  # alpha blends: Gaussian width as a fraction of the spacing
    # alpha blends: the width of each piece from its own neighbours' spacing (dense centres at
    # a sharp bump get narrow weights) instead of one width from the mean spacing
    local_widths: bool = False
    # alpha blends: pieces kept as polynomials in alpha - c_i (``centered`` components) instead
    # of expanded into raw powers of alpha (up to four raw terms per selected term, with
    # cancelling coefficients)
    centered: bool = False
    # alpha blends: "gaussian" (normalized Gaussian weights of width blend_width) or "compact"
    # (C-infinity weights of compact support: only the two pieces around alpha count, so a
    # model of many pieces costs little more to evaluate than one of few)
    blend: str = "gaussian"
    # training grids' alpha steps (deg): static parts, and the surface parts and ramp corners.
    # The GTM's tables have breakpoints every 1 deg at -5..30 deg: a compact blend fitted only
    # there can swing between them (its pieces may differ where no point holds them)
    alpha_steps: tuple[float, float] = (0.5, 1.0)
    # the shape of the smooth holds (inputs to the box, ramps to their corner): "tanh", or
    # "rational" (C4, no exp: a ramp model holds dozens of ranges, two exp each per f)
    hold: str = "tanh"
    blend2_alpha_centers: list[float] = field(default_factory=list)
    blend2_piece_terms: int = 6
    # damage increments: identified where damaged flight is analysed (trims, continuation in
    # the damage fraction), inputs held to that box beyond it; budget in % of the base
    # coefficient's rms over the whole box
    damage_alpha: tuple[float, float] = (-5 * D, 30 * D)
    damage_beta: tuple[float, float] = (-15 * D, 15 * D)
    damage_budget_percent: float = 1.5
    damage_max_terms: int = 10  # plain polynomials (every term costs in f, A, B)
    # the damage budgets' reference: the base coefficient's rms over the whole box ("box") or
    # over the damage box ("damage": the lateral coefficients are far larger at high alpha, so
    # 1.5 % of the whole box's CY rms drops the wingtip's CY increment that its trim needs)
    damage_budget_reference: str = "box"
    part_centers: dict[str, list[float]] = field(default_factory=dict)  # "CX": denser centers
    # surfaces whose increments are identified as smooth ramps between the table's deflection
    # breakpoints (see _ramp_parts): budget per corner (% of the coefficient's rms) and the
    # largest number of terms per blended piece of each corner's (alpha, beta) function
    ramps: tuple[str, ...] = ()  # "aileron" (every coefficient) or "CY.aileron" (one)
    ramp_budget_percent: float = 1.8
    ramp_budgets: dict[str, float] = field(default_factory=dict)  # "CY.aileron": every corner
    # surfaces whose tables are mirror-symmetric (C(alpha, -beta, -e) = +-C(alpha, beta, e), +
    # for CX, CZ, Cm): only the positive corners are fitted, the negative ones are their mirror
    # images, and the increment is written exactly as P(alpha, beta) sat(e) + Q(alpha, beta)
    # (r_+(e) - r_-(e)) (P, Q the beta-parity parts): the parity part that goes with the
    # symmetric saturation sat = r_+ + r_- is stored once instead of twice (_mirrored_ramp)
    ramp_mirror: tuple[str, ...] = ()
    ramp_piece_terms: int = 12
    # the ramp corners' blend centres (rad; default blend_centers): the compact blend counts
    # two pieces at any alpha, so denser centres cost the simulation nothing
    ramp_centers: list[float] = field(default_factory=list)
    ramp_piece_caps: dict[str, int] = field(default_factory=dict)  # "Cn.rudder": cap per piece
    # the ramp corners' pieces centred at alpha <= ramp_trim_alpha (where trims and damaged
    # trims live) get ramp_trim_factors["C.surface"] times the corner's budget: the whole-box
    # budget is set by the large increments at high alpha, too loose for the trims
    ramp_trim_alpha: float = -math.inf
    ramp_trim_factors: dict[str, float] = field(default_factory=dict)  # "Cn.aileron": 0.4
    ramp_trim_alphas: dict[str, float] = field(default_factory=dict)  # per part, rad
    trim_alpha_max: float = -math.inf  # set from the two above for ramp parts
    trim_budget_factor: float = 1.0
    ramp_beta_order: int = 6

    def erange(self, e) -> tuple[float, float]:
        """Validity range of a surface effector (default: its limits)."""
        return self.effector_ranges.get(e.name, (e.min, e.max))


PLANS = {
    # the gtm shipped until stop 20: Gaussian blends, surfaces as polynomials in the deflection.
    # Kept as the base of the ramp plans and for comparison; build it with
    #     python scripts/build_models.py gtm_gauss --out DIR
    "gtm_gauss": Plan(
        name="gtm_gauss",
        loader="gtm_designsim",
        description="NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF "
        "(surfaces as polynomials in the deflection, Gaussian blends)",
        alpha=(-5 * D, 85 * D),
        beta=(-45 * D, 45 * D),
        rates={"p_hat": (-0.107, 0.107), "q_hat": (-0.0075, 0.0075), "r_hat": (-0.112, 0.112)},
        blend_centers=[d * D for d in (-5, 4, 11, 17, 24, 32, 42, 54, 68, 85)],
        budget_percent=2.5,
        static_beta_order=6,
        max_piece_terms=14,
        effector_beta_order=4,
        effector_orders={"elevator": 4, "aileron": 4, "rudder": 4},
        relative_floor={"CX": 0.03},
        # the elevator increments are piecewise linear in the deflection (10-deg breakpoints):
        # blended in alpha and the deflection (centres mid-segment). (Doing the same for the
        # aileron and rudder, tried, cost 40 % more terms for no better trims.)
        blend2={"elevator": [d * D for d in (-25, -15, -5, 5, 15)]},
        blend2_width=0.15,
        blend2_alpha_centers=[d * D for d in (-5, 5, 13, 21, 30, 38, 46, 54, 62, 72, 85)],
        part_centers={
            "CX": [d * D for d in (-5, 2, 6, 8, 10, 12, 14, 16, 19, 24, 30, 40, 55, 70, 85)]
        },  # the CX bump at 8-14 deg
        piece_terms={
            **{f"{c}.{e}": 6 for c in COEFFICIENTS["body"] for e in ("aileron", "rudder")},
            **{f"{c}.{r}": 6 for c in COEFFICIENTS["body"] for r in ("p_hat", "q_hat", "r_hat")},
            **{f"{c}.elevator": 20 for c in COEFFICIENTS["body"]},
        },
        effector_beta_orders={"elevator": 2},
        # aileron and rudder are V-shaped at zero deflection and very large at alpha 60-85 deg
        # (CY up to 2.8), which no polynomial in the deflection follows: the plans "gtm_ramps"
        # and "gtm" (below) fit every surface as ramps between the table breakpoints (rms
        # errors CX 7.6, CY 4.3, CZ 1.2, Cl 5.7, Cm 2.8, Cn 6.4 % against 21, 44, 3.2, 18, 6.2,
        # 40 % here; docs/shipped_models.md).
        ramps=(),
        beta_weight=9.0,
        budgets={
            "CX.static": 0.8,
            "CZ.static": 0.3,
            "Cm.static": 0.25,
            "CX.elevator": 1.0,
            "CZ.elevator": 0.4,
            "Cm.elevator": 0.35,
            "CY.static": 1.0,
            "Cl.static": 1.0,
            "Cn.static": 1.0,
            "CX.q_hat": 1.0,
            "CZ.q_hat": 1.0,
            "Cm.q_hat": 1.0,
        },  # fmt: skip
    ),
    "f16": Plan(
        name="f16",
        loader="f16_stevens_lewis",
        description="F-16 (Stevens & Lewis data), polynomial aerodynamics identified by MOF",
        alpha=(-10 * D, 45 * D),
        beta=(-30 * D, 30 * D),
        rates={"p_hat": (-0.1, 0.1), "q_hat": (-0.05, 0.05), "r_hat": (-0.1, 0.1)},
        # centres at the middle of the 5-deg table segments: the blend follows each segment's
        # slope there (the stability derivatives), not a global least-squares compromise
        blend_centers=[d * D for d in np.arange(-7.5, 45, 5.0)],
        blend_width=0.25,
        piece_alpha_order=2,
        rate_order=1,
        force_blend=("CX", "CZ", "Cm"),
        static_beta_order=7,
        effector_orders={"elevator": 4},
        piece_terms={"CX.elevator": 20, "Cm.elevator": 16, "Cl.static": 20, "Cn.static": 20},
        beta_weight=4.0,
        effector_weights={"elevator": (4.0, 6 * D)},  # trims at speed: small deflections
        relative_floor={"CX": 0.02},
        # the CX(alpha, de) table is V-shaped at de = 0 (trims at speed sit at de ~ -1 deg):
        # sharp deflection blending follows each segment's slope
        blend2={"elevator": [d * D for d in (-18, -6, 6, 18)]},
        blend2_width=0.15,
        budgets={
            "CX.static": 0.3,
            "CX.elevator": 0.4,
            "CZ.static": 0.3,
            "CZ.elevator": 0.3,
            "Cm.static": 0.4,
            "Cm.elevator": 0.5,
        },  # fmt: skip
    ),
}

# Every surface increment as ramps between the table's deflection breakpoints (_ramp_parts), with
# Gaussian blend weights: the closest fit, at 1.46x the shipped gtm's CPU per RK4 step (all its
# pieces count at every alpha). Build it with
#     python scripts/build_models.py gtm_ramps --out DIR
PLANS["gtm_ramps"] = dataclasses.replace(
    PLANS["gtm_gauss"],
    name="gtm_ramps",
    description="NASA GTM T2 5.5% subscale, polynomial aerodynamics identified by MOF "
    "(surface increments as ramps between the table breakpoints)",
    # every surface increment is piecewise linear in the deflection (elevator 10-deg
    # breakpoints, aileron 10, rudder 10/30): ramps between the table's breakpoints, each
    # corner a blended function of (alpha, beta) times the deflection held (C2) to
    # 0..corner (_ramp_parts). Aileron and rudder are V-shaped at zero deflection and very
    # large at alpha 60-85 deg (CY up to 2.8): no polynomial in the deflection follows them
    # (CY 44 %, Cn 40 % rms error with the former plan). Their tables are mirror-symmetric,
    # so only the positive corners are fitted (ramp_mirror). Per-part budgets and piece caps
    # below (about 4,200 terms): the lateral corners at high alpha (caps 12) decide the level
    # branch's end (the rudder at its limit, tables 50.9-53.9 ft/s); the corners the trims
    # sit on get tighter budgets (``budgets``, by corner label).
    ramps=("elevator", "aileron", "rudder"),
    ramp_mirror=("aileron", "rudder"),
    ramp_piece_terms=10,
    ramp_piece_caps={"Cn.aileron": 12, "Cn.rudder": 12, "CY.rudder": 12},
    ramp_budgets={
        "CX.elevator": 3.0,
        "CZ.elevator": 1.0,
        "Cm.elevator": 1.2,
        "CX.aileron": 4.5,
        "CX.rudder": 4.5,
        "CY.aileron": 4.0,
        "CY.rudder": 4.0,
        "CZ.aileron": 3.0,
        "CZ.rudder": 3.0,
        "Cl.aileron": 3.5,
        "Cl.rudder": 3.5,
        "Cm.aileron": 3.0,
        "Cm.rudder": 3.0,
        "Cn.aileron": 3.5,
        "Cn.rudder": 3.5,
    },  # fmt: skip
    blend2={},  # the elevator is a ramp too
    # the rate tables are piecewise linear in the rate (14 breakpoints) and strongly nonlinear
    # at alpha 36-50 deg: order 7 on a grid holding the breakpoints (Cl rms error in p_hat
    # 2.5 -> 0.4 %, in r_hat 3.3 -> 1.4 %); the lateral rate pieces up to 10 terms
    rate_order=7,
    rate_breakpoint_grid=True,
    # pieces as polynomials in alpha - c_i, each weight as wide as its own neighbours' gaps
    centered=True,
    local_widths=True,
    piece_terms={
        **{f"{c}.{r}": 6 for c in COEFFICIENTS["body"] for r in ("p_hat", "q_hat", "r_hat")},
        **{f"{c}.{r}": 10 for c in ("Cl", "Cn") for r in ("p_hat", "r_hat")},
    },
    effector_beta_orders={},
    # the aileron pieces below alpha 33 deg of CY at 0.3 of the corner budget: the damaged
    # trim with the left wingtip off (aileron held at -20 deg, sideslip -7.7 deg) is set by CY
    ramp_trim_alpha=33 * D,
    ramp_trim_factors={"CY.aileron": 0.3},
    # damage budgets against the damage box's rms (the wingtip's CY increment is kept), up to
    # 16 terms per component
    damage_budget_reference="damage",
    damage_max_terms=16,
    budgets={
        **{k: v for k, v in PLANS["gtm_gauss"].budgets.items() if ".elevator" not in k},
        # the corners the trims sit on (elevator 0..-12 deg, aileron -1..-5 deg up to
        # alpha 31 deg): tighter, so the trims there stay within 0.5 deg of alpha
        "Cm.elevator-10": 0.6,
        "Cm.elevator+10": 0.6,
        "CZ.elevator-10": 0.5,
        "CZ.elevator+10": 0.6,
        # the trims at 52-72 ft/s are post-stall (alpha 33-56 deg, elevator -20..-30 deg) and
        # sensitive: a constant Cl offset of 0.001 (1.3 % of its rms) moves their elevator by
        # up to 4 deg, a CZ offset of 0.01 their thrust by up to 16 %. Tighter budgets on the
        # corners and the static parts they sit on
        "CZ.static": 0.15,
        "Cm.static": 0.12,
        "CZ.elevator-20": 0.5,
        "CZ.elevator-30": 0.5,
        "Cm.elevator-20": 0.35,
        "Cm.elevator-30": 0.4,
        "CZ.aileron+-10": 0.35,
        "CZ.aileron+-20": 0.8,
        "Cm.aileron+-10": 0.6,
        "Cm.aileron+-20": 1.0,
        "Cl.aileron+-10": 2.0,
        "Cl.aileron+-20": 3.0,
        "CZ.rudder+-10": 0.6,
        "Cm.rudder+-10": 1.0,
        "Cn.rudder+-10": 2.5,
        "Cn.rudder+-30": 2.0,
        "Cn.aileron+-10": 2.5,
        "Cn.aileron+-20": 2.5,
        **{f"{c}.{r}": 1.0 for c in ("Cl", "Cn") for r in ("p_hat", "r_hat")},
        # the pitch-rate parts at a trim's small q_hat (the turn at 96 ft/s: Cm's q part
        # 0.0018 off, 13 % of the table's Cm_q there) and the CY rate parts (CY 4.6 -> 3.5 %)
        "Cm.q_hat": 0.3,
        "CZ.q_hat": 0.3,
        "CX.q_hat": 0.5,
        "CY.p_hat": 1.0,
        "CY.r_hat": 1.0,
    },
    # static parts on a 0.25-deg alpha grid (the tables' breakpoints and their midpoints at
    # -5..30 deg): eigenvalue error 90th percentile 17.4 -> 14.9 %, and a compact blend fitted
    # on the 0.5-deg grid swings by +-0.006 in CX between the 1-deg breakpoints
    alpha_steps=(0.25, 1.0),
    # the deflection holds of the ~25 ramp ranges without exp (two per range per f): the
    # compiled RK4 step 9.74 -> 7.06 us (gtm 4.81 us in the same run); the fit is the same
    # (the hold shape enters only the rounded bends; header CX 6.83 -> 6.98 %), trims unchanged
    hold="rational",
)
# The shipped gtm: gtm_ramps with compact blend weights (two pieces evaluated at any alpha, all
# the model's piece coefficients one interpolation per centre set; docs/shipped_models.md), up
# to 30 terms per damage increment (the left wingtip's Cl(alpha, beta) needs them: its damaged
# trim's sideslip 1.14 -> 0.51 deg), and Cn's rudder corners blended in alpha (up to 20 terms
# per piece, 0.7 of the corner budget below alpha 33 deg: as single polynomials they left Cn
# 0.002-0.003 low at alpha 13-17 deg, sideslip -7..-25 deg, and the stuck-aileron branch ran
# into the rudder limit at 90 ft/s instead of flying on to the thrust limit as the tables').
# Stop 22, for the <= 3 % rms of every coefficient over the whole box (CX 7.4, CY 4.4, Cl 5.6,
# Cn 4.1 % before, the error at alpha 54-85 deg, three table segments per piece):
# - ramp corners on denser centres at high alpha (_DENSE: compact weights, so the simulation
#   still evaluates two pieces per alpha; the steady system's sum form pays for every term),
#   aileron and rudder corners of CX, CY, Cl, Cn at 1.5 % with up to 14-22 terms per piece;
# - CZ's and Cm's static parts on centres 2 deg apart through the stall (_STALL, as CX's;
#   1-deg centres, tried, made Cm's slope positive within 12.8-13.2 deg (+0.16 per deg, the
#   table's -0.008) and a spurious static instability at 92 ft/s);
# - the trims (alpha to 60 deg) as the acceptance sets them, each defect found with hybrids
#   (one coefficient part from the tables): climb at 60 ft/s (elevator 2.3 deg off) from Cl's
#   aileron corner at alpha 44 deg (0.0007, aileron power there 0.0005 per deg): 0.25 of its
#   budget up to 55 deg; level at 60 ft/s and turn at 84 ft/s from Cm's and CZ's elevator
#   corners -20 and -30 deg (0.2 and 0.25 %, 22 terms); Cl's rate parts on _DENSE; the lateral
#   static parts at 0.5 % (eigenvalue 90th percentile 15.0 -> 14.5 %);
# - Cm's and CZ's rudder corners at 1.0 %: at 3 % Cm's rudder part was 0.017 low at alpha
#   13-25 deg, sideslip -5..-25 deg, rudder -6..-22 deg, and the stuck-aileron branch ended at
#   the elevator limit (80.7 ft/s, sideslip -22 deg) instead of the thrust limit;
# - CZ's elevator corners -10 and +10 deg blended at 0.25 and 0.3 %: as plain polynomials
#   (0.5 %) they put the level trim at 90 ft/s (alpha 15.6 deg, in the stall break) 4.9 % off
#   in thrust and 1.35 deg in elevator;
# - Cn's rudder corners at 1.5 % (were 2.5 and 2.0): on the denser centres the stuck-aileron
#   S had a second, tiny S inside it (folds 92.252 and 92.258 ft/s); at 1.5 % it is one S
#   (folds 92.06 and 92.37 ft/s; tables 92.30 and 92.55), then the thrust limit (73.76 ft/s;
#   tables 73.75).
_DENSE = [d * D for d in (-5, 4, 11, 17, 24, 32, 42, 48, 54, 61, 68, 76, 85)]
_STALL = [d * D for d in (-5, 2, 6, 8, 10, 12, 14, 16, 19, 24, 30, 40, 55, 70, 85)]
PLANS["gtm"] = dataclasses.replace(
    PLANS["gtm_ramps"], name="gtm", blend="compact", damage_max_terms=30,
    force_blend=("Cn",),
    ramp_centers=_DENSE,
    part_centers={**PLANS["gtm_ramps"].part_centers, "CZ": _STALL, "Cm": _STALL,
                  **{f"{c}_{r}": _DENSE for c in ("Cl", "Cn") for r in ("p_hat", "r_hat")}},
    piece_terms={**PLANS["gtm_ramps"].piece_terms, "Cm.static": 22, "CZ.static": 22},
    ramp_budgets={**PLANS["gtm_ramps"].ramp_budgets, "CX.elevator": 2.0,
                  **{f"{c}.{e}": 1.5 for c in ("CX", "CY", "Cl") for e in ("aileron", "rudder")},
                  "Cn.aileron": 1.5, "Cm.rudder": 1.0, "CZ.rudder": 1.0},
    ramp_piece_caps={**PLANS["gtm_ramps"].ramp_piece_caps, "Cn.rudder": 20, "Cn.aileron": 16,
                     "CX.elevator": 14, "CX.aileron": 16, "CX.rudder": 16,
                     "CY.aileron": 14, "CY.rudder": 14, "Cl.rudder": 14,
                     "Cl.aileron": 22, "Cm.elevator": 22, "CZ.elevator": 22, "Cm.rudder": 14,
                     "CZ.rudder": 14},
    budgets={**PLANS["gtm_ramps"].budgets, "Cl.aileron+-10": 1.0, "Cl.aileron+-20": 1.5,
             "Cn.aileron+-10": 1.5, "Cn.aileron+-20": 1.5, "Cm.elevator-20": 0.2,
             "Cm.elevator-30": 0.2, "CZ.elevator-20": 0.25, "CZ.elevator-30": 0.25,
             "Cl.p_hat": 0.6, "CY.static": 0.5, "Cl.static": 0.5, "Cn.static": 0.5,
             "Cm.rudder+-10": 0.8, "CZ.rudder+-10": 0.6, "CZ.elevator-10": 0.25,
             "CZ.elevator+10": 0.3, "Cn.rudder+-10": 1.5, "Cn.rudder+-30": 1.5},
    ramp_trim_factors={**PLANS["gtm_ramps"].ramp_trim_factors, "Cn.rudder": 0.7,
                       "Cl.aileron": 0.25},
    ramp_trim_alphas={"Cl.aileron": 55 * D},
    description=PLANS["gtm_ramps"].description.replace("breakpoints)", "breakpoints, compact "
                                                       "blend weights)"),
)  # fmt: skip
SHIPPED = ("gtm", "f16")  # written into the package (src/upsetlab/model/builtin)


def reference_spec(plan: Plan) -> AircraftSpec:
    from upsetlab import reference

    return getattr(reference, plan.loader)()


class TableModel:
    """Evaluate the coefficients of a spec at arrays of inputs (NumPy backend, exact)."""

    def __init__(self, spec: AircraftSpec) -> None:
        self.spec = spec
        self.inputs = list(FLIGHT_INPUTS) + [e.name for e in spec.effectors]

    def __call__(self, coef: str, **values) -> np.ndarray:
        n = max(np.size(v) for v in values.values())
        env = {k: np.zeros(n) for k in self.inputs}
        env.update({k: np.broadcast_to(np.asarray(v, dtype=float), (n,))
                    for k, v in values.items()})  # fmt: skip
        comps = self.spec.aerodynamics.coefficients.get(coef, [])
        return sum((c.evaluate(NUMPY, env) for c in comps), np.zeros(n))

    def magnitude(self, coef: str, **values) -> np.ndarray:
        """sum over all terms of |term| (the scale of the rounding errors of the sum)."""
        n = max(np.size(v) for v in values.values())
        env = {k: np.zeros(n) for k in self.inputs}
        env.update({k: np.broadcast_to(np.asarray(v, dtype=float), (n,))
                    for k, v in values.items()})  # fmt: skip
        return sum((term_magnitude(c, env) for c in self.spec.aerodynamics.coefficients[coef]),
                   np.zeros(n))  # fmt: skip


def _abs_terms(terms, env) -> np.ndarray:
    out = 0.0
    for t in terms:
        v = abs(t.coefficient)
        for k, e in t.powers.items():
            v = v * np.abs(env[k]) ** e
        out = out + v
    return out


def term_magnitude(comp, env) -> np.ndarray:
    """sum |term| of a polynomial or blended component (weights included)."""
    if isinstance(comp, PolynomialComponent):
        return _abs_terms(comp.terms, env)
    if isinstance(comp, BlendedPolynomialComponent):
        ws = comp.piece_weights(NUMPY, env)
        return sum(w * _abs_terms(p, comp.piece_env(NUMPY, env, i))
                   for i, (w, p) in enumerate(zip(ws, comp.pieces, strict=True)))  # fmt: skip
    return 0.0  # a table component (``build(only=...)`` keeps the reference's own)


def _component_dict(comp, box: dict, hold: str = "tanh") -> dict:
    """A fitted component with its validity box and the inputs it holds to the box.

    A ramp component (:func:`_ramp_component`) holds its surface to the ramp's own range.
    ``hold``: the shape of the hold (``Plan.hold``).
    """
    validity = {k: box[k] for k in sorted(comp.input_names()) if k in box}
    held = {k: v for k, v in validity.items() if k in _nonlinear_inputs(comp)}
    held.update({k: list(v) for k, v in _RAMP_HOLDS.get(comp.name, {}).items()})
    update = {"validity": validity, "saturation": held}
    if held and hold != "tanh":
        update["hold"] = hold
    return comp.model_copy(update=update).model_dump(mode="json", exclude_none=True)


def _nonlinear_inputs(comp) -> set[str]:
    """Inputs a component must hold to its box: those it is nonlinear in (and the blend input).

    An input that enters only linearly (a damping term ``C(alpha) * q_hat``) extrapolates
    like the table it was fitted to and cannot blow up; holding it would cut the damping.
    """
    if isinstance(comp, PolynomialComponent):
        pieces = [comp.terms]
        out: set[str] = set()
    else:
        pieces = comp.pieces
        out = {comp.blend_input}
    for terms in pieces:
        for t in terms:
            out |= {k for k, e in t.powers.items() if e > 1}
    return out


def _grid(*axes):
    mesh = np.meshgrid(*axes, indexing="ij")
    return [m.ravel() for m in mesh]


def _n_terms(comp) -> int:
    if isinstance(comp, PolynomialComponent):
        return len(comp.terms)
    if isinstance(comp, BlendedPolynomialComponent):
        return sum(len(p) for p in comp.pieces)
    return 0  # a table component (``build(only=...)``)


def _rms(x) -> float:
    return float(np.sqrt(np.mean(np.square(x))))


# ------------------------------------------------------------------------------------------
# fitting one part
# ------------------------------------------------------------------------------------------
def _weights(data, plan: Plan):
    w = None
    if plan.beta_weight > 0 and "beta" in data:
        w = 1.0 + plan.beta_weight * np.exp(-0.5 * (data["beta"] / plan.beta_width) ** 2)
    for e, (k, width) in plan.effector_weights.items():
        if e in data:
            we = 1.0 + k * np.exp(-0.5 * (data[e] / width) ** 2)
            w = we if w is None else w * we
    if "_w" in data:
        w = data["_w"] if w is None else w * data["_w"]
    return w


def _mof_budget(data, inputs, orders, seed, budget, cap, plan: Plan):
    """MOF forward model with the fewest terms whose training rms error is <= budget."""
    from upsetlab.ident import mof

    kw = dict(max_total_order=sum(orders.values()), seed=seed, method="forward",
              sigma_max2=0.0, keep_basis=False, weights=_weights(data, plan))  # fmt: skip
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        path = mof(data, "z", inputs, orders, max_terms=cap, refine=False, **kw)
        mse = np.asarray(path.mse_curve)
        ok = np.flatnonzero(np.sqrt(mse) <= budget)
        j = int(ok[0]) + 1 if ok.size else len(mse)
        res = mof(data, "z", inputs, orders, max_terms=j, refine=True, **kw)
    return res


def _expand_shift(terms, coefs, name: str, c: float) -> dict[tuple, float]:
    """Terms in ``(name - c)`` -> raw powers of ``name``: ``{sorted powers: coefficient}``."""
    out: dict[tuple, float] = {}
    for t, b in zip(terms, coefs, strict=True):
        k = t.get(name, 0)
        rest = {n: e for n, e in t.items() if n != name}
        for j in range(k + 1):
            p = dict(rest)
            if j:
                p[name] = j
            key = tuple(sorted(p.items()))
            out[key] = out.get(key, 0.0) + float(b) * math.comb(k, j) * (-c) ** (k - j)
    return out


def _columns(x: dict, keys: list[tuple]) -> np.ndarray:
    n = len(next(iter(x.values())))
    a = np.empty((n, len(keys)))
    for i, key in enumerate(keys):
        col = np.ones(n)
        for nm, e in key:
            col = col * x[nm] ** e
        a[:, i] = col
    return a


def _blend_widths(centers: list[float], plan: Plan) -> float | list[float]:
    """The Gaussian width(s) of an alpha blend: ``blend_width`` times the mean spacing, or
    (``local_widths``) times the mean of each centre's gaps to its neighbours."""
    if not plan.local_widths:
        return plan.blend_width * (centers[-1] - centers[0]) / (len(centers) - 1)
    gaps = np.diff(centers)
    near = np.concatenate([gaps[:1], 0.5 * (gaps[1:] + gaps[:-1]), gaps[-1:]])
    return [float(plan.blend_width * g) for g in near]


def _blended(data, inputs, orders, seed, budget, plan: Plan, label: str):
    """Gaussian-blended pieces in alpha, each fitted in alpha - c_i, joint ridge refit."""
    coef = label.split("_")[0]
    centers = list(plan.part_centers.get(label, plan.part_centers.get(coef, plan.blend_centers)))
    width = _blend_widths(centers, plan)
    a = data["alpha"]
    local = dict(orders)
    local["alpha"] = min(orders["alpha"], plan.piece_alpha_order)
    pieces: list[dict[tuple, float]] = []
    for i, c in enumerate(centers):
        lo = -math.inf if i == 0 else centers[i - 1] - 0.25 * (c - centers[i - 1])
        hi = math.inf if i == len(centers) - 1 else centers[i + 1] + 0.25 * (centers[i + 1] - c)
        sel = (a >= lo) & (a <= hi)
        sub = {k: v[sel] for k, v in data.items()}
        sub["alpha"] = sub["alpha"] - c  # centred variable
        cap = plan.piece_terms.get(label.replace("_", ".", 1), plan.max_piece_terms)
        scale = plan.trim_budget_factor if c <= plan.trim_alpha_max else 1.0
        res = _mof_budget(sub, inputs, local, seed, budget * scale, cap, plan)
        if plan.centered:
            terms = [tuple(sorted(t.items())) for t in res.terms]
            pieces.append({k: float(b) for k, b in zip(terms, res.coefficients, strict=True)})
        else:
            pieces.append(_expand_shift(res.terms, res.coefficients, "alpha", c))
    comp = _blended_component(centers, width, pieces, label, plan.centered, plan.blend)
    # joint refit, regularized towards the local fits
    ws = comp.weights(NUMPY, a)
    blocks, x0, index = [], [], []
    for i, piece in enumerate(pieces):
        keys = list(piece)
        xd = comp.piece_env(NUMPY, data, i)
        blocks.append(_columns(xd, keys) * np.broadcast_to(ws[i], a.shape)[:, None])
        x0.extend(piece[k] for k in keys)
        index.extend((i, k) for k in keys)
    mat = np.hstack(blocks)
    wts = _weights(data, plan)
    zr = data["z"]
    if wts is not None:
        sw = np.sqrt(wts / wts.mean())
        mat *= sw[:, None]
        zr = zr * sw
    scale = np.linalg.norm(mat, axis=0)
    scale[scale == 0] = 1.0
    mat /= scale
    x0 = np.asarray(x0) * scale
    lam = plan.ridge
    lhs = mat.T @ mat + lam * np.eye(mat.shape[1])
    rhs = mat.T @ zr + lam * x0
    x = np.linalg.solve(lhs, rhs) / scale
    for (i, k), v in zip(index, x, strict=True):
        pieces[i][k] = float(v)
    return _blended_component(centers, width, pieces, label, plan.centered, plan.blend)


def _blended2(data, inputs, orders, seed, budget, plan: Plan, label: str, e2: str):
    """Blended in alpha and in surface ``e2``: local pieces on overlapping (alpha, e2) boxes,
    each fitted in ``alpha - c_i`` (and raw ``e2``, so every term keeps the seed), then a
    joint ridge refit with the product weights."""
    ca = list(plan.blend2_alpha_centers or plan.blend_centers)
    ce = list(plan.blend2[e2])
    wa = plan.blend_width * (ca[-1] - ca[0]) / (len(ca) - 1)
    we = plan.blend2_width * (ce[-1] - ce[0]) / (len(ce) - 1)
    a, e = data["alpha"], data[e2]
    local = dict(orders)
    local["alpha"] = min(orders["alpha"], plan.piece_alpha_order)
    local[e2] = min(orders[e2], 2)

    def window(cs, i):
        lo = -math.inf if i == 0 else cs[i - 1] - 0.25 * (cs[i] - cs[i - 1])
        hi = math.inf if i == len(cs) - 1 else cs[i + 1] + 0.25 * (cs[i + 1] - cs[i])
        return lo, hi

    pieces: list[dict[tuple, float]] = []
    for i, c in enumerate(ca):
        alo, ahi = window(ca, i)
        for j in range(len(ce)):
            elo, ehi = window(ce, j)
            sel = (a >= alo) & (a <= ahi) & (e >= elo) & (e <= ehi)
            sub = {k: v[sel] for k, v in data.items()}
            sub["alpha"] = sub["alpha"] - c
            try:
                res = _mof_budget(sub, inputs, local, seed, budget, plan.blend2_piece_terms, plan)
                pieces.append(_expand_shift(res.terms, res.coefficients, "alpha", c))
            except Exception:  # noqa: BLE001 - a corner box with too few distinct values
                pieces.append({})
    comp = BlendedPolynomialComponent(
        name=label, blend_input="alpha", centers=[float(x) for x in ca], width=float(wa),
        blend_input_2=e2, centers_2=[float(x) for x in ce], width_2=float(we),
        pieces=[[Monomial(coefficient=1.0, powers=dict(k)) for k in p] or
                [Monomial(coefficient=0.0, powers={e2: 1})] for p in pieces],
    )  # fmt: skip
    env = {k: v for k, v in data.items() if k != "z"}
    ws = comp.piece_weights(NUMPY, env)
    blocks, x0, index = [], [], []
    for i, piece in enumerate(pieces):
        keys = list(piece)
        if not keys:
            continue
        blocks.append(_columns(data, keys) * np.broadcast_to(ws[i], a.shape)[:, None])
        x0.extend(piece[k] for k in keys)
        index.extend((i, k) for k in keys)
    mat = np.hstack(blocks)
    wts = _weights(data, plan)
    zr = data["z"]
    if wts is not None:
        sw = np.sqrt(wts / wts.mean())
        mat *= sw[:, None]
        zr = zr * sw
    scale = np.linalg.norm(mat, axis=0)
    scale[scale == 0] = 1.0
    mat /= scale
    x0 = np.asarray(x0) * scale
    lam = plan.ridge
    x = np.linalg.solve(mat.T @ mat + lam * np.eye(mat.shape[1]), mat.T @ zr + lam * x0) / scale
    for (i, k), v in zip(index, x, strict=True):
        pieces[i][k] = float(v)
    return BlendedPolynomialComponent(
        name=label, blend_input="alpha", centers=[float(x) for x in ca], width=float(wa),
        blend_input_2=e2, centers_2=[float(x) for x in ce], width_2=float(we),
        pieces=[[Monomial(coefficient=v, powers=dict(k)) for k, v in p.items() if v != 0.0]
                for p in pieces],
    )  # fmt: skip


def _blended_component(centers, width, pieces, label, centered=False, blend="gaussian"):
    if blend == "compact":
        widths = {"blend": "compact"}
    else:
        widths = {"widths": width} if isinstance(width, list) else {"width": float(width)}
    return BlendedPolynomialComponent(
        name=label,
        blend_input="alpha",
        centers=[float(c) for c in centers],
        centered=centered,
        **widths,
        pieces=[
            [Monomial(coefficient=v, powers=dict(k)) for k, v in p.items() if v != 0.0]
            for p in pieces
        ],  # fmt: skip
    )


def _error(comp, check) -> float:
    """Rms error of a part on its check points (absolute)."""
    env = {k: np.asarray(v, dtype=float) for k, v in check.items() if k != "z"}
    pred = np.broadcast_to(comp.evaluate(NUMPY, env), check["z"].shape)
    return _rms(pred - check["z"])


def _fit(data, check, inputs, orders, seed, budget, plan: Plan, label: str):
    """Plain MOF polynomial; blended in alpha if the plain one misses the budget."""
    res = _mof_budget(data, inputs, orders, seed, budget, plan.max_terms, plan)
    comp = res.to_component(name=label, validity=None)
    err = _error(comp, check)
    kind = "polynomial"
    if err <= 0.1 * budget:  # the part is a polynomial (e.g. linear in the deflection)
        return comp, err, kind
    if label.split("_")[0] in plan.force_blend:
        err = math.inf
    e2 = next((e for e in plan.blend2 if e in inputs and e != "alpha"), None)
    if e2 is not None:
        bcomp = _blended2(data, inputs, orders, seed, budget, plan, label, e2)
        berr = _error(bcomp, check)
        if berr < err:
            return bcomp, berr, "blended2"
    if err > budget and "alpha" in inputs and len(plan.blend_centers) > 1:
        bcomp = _blended(data, inputs, orders, seed, budget, plan, label)
        berr = _error(bcomp, check)
        if berr < err:
            comp, err, kind = bcomp, berr, "blended"
    return comp, err, kind


def _box_points(plan: Plan, surfaces, rng: np.random.Generator, n: int) -> dict:
    pts = {"alpha": rng.uniform(*plan.alpha, n), "beta": rng.uniform(*plan.beta, n)}
    for r, (r0, r1) in plan.rates.items():
        pts[r] = rng.uniform(r0, r1, n)
    for e in surfaces:
        pts[e.name] = rng.uniform(*plan.erange(e), n)
    return pts


# ------------------------------------------------------------------------------------------
# surface increments as smooth ramps between the table's deflection breakpoints
# ------------------------------------------------------------------------------------------
_RAMP_HOLDS: dict[str, dict[str, tuple[float, float]]] = {}  # component name -> held range
# a range [m, c - m] held with margin SATURATION_MARGIN * (c - 2 m) approaches 0 and c
SATURATION_MARGIN_RAMP = SATURATION_MARGIN / (1.0 + 2.0 * SATURATION_MARGIN)


def _ramp_box(corner: float, edge: bool = False) -> tuple[float, float]:
    """Hold range of the ramp from 0 to ``corner``: its inputs are held (C2, tanh) to
    ``[m, corner - m]`` (mirrored for a negative corner), ``m`` the hold margin of
    :func:`~upsetlab.model.aero.components._smooth_hold_expr` (5 % of the range), so the held
    deflection runs from 0 to ``corner`` with both bends rounded symmetrically about them.

    At the ``edge`` of the surface's range the outer bend is put beyond it (``[m', corner]``,
    the held deflection approaching ``corner + 5 %`` past the limit): the increment is the
    table's up to the full deflection, which trims at a limit (the wingtip-damage trim with the
    aileron at -20 deg, the slowest level trims near -30 deg of elevator) use."""
    c = abs(corner)
    if edge:
        lo = SATURATION_MARGIN * c / (1.0 + SATURATION_MARGIN)
        return (lo, c) if corner > 0 else (-c, -lo)
    m = SATURATION_MARGIN_RAMP * c
    return (m, c - m) if corner > 0 else (-c + m, -m)


def _table_breakpoints(ref: AircraftSpec, c: str, name: str, lo: float, hi: float) -> np.ndarray:
    """The breakpoints in ``name`` of the tables of coefficient ``c`` within [lo, hi], with 0
    and both ends."""
    bps = {lo, hi, 0.0}
    for comp in ref.aerodynamics.coefficients.get(c, []):
        if getattr(comp, "inputs", None) and name in comp.inputs:
            bps |= {float(x) for x in comp.breakpoints[comp.inputs.index(name)]
                    if lo - 1e-12 <= x <= hi + 1e-12}  # fmt: skip
    return np.array(sorted(bps))


def _ramp_corners(ref: AircraftSpec, c: str, e, plan: Plan) -> list[tuple]:
    """``(corner, inner, outer)`` breakpoints of the table of surface ``e`` in coefficient ``c``:
    every non-zero breakpoint within the validity range, its neighbour towards 0, and its
    neighbour away from 0 (None at the range's edge)."""
    bp = list(_table_breakpoints(ref, c, e.name, *plan.erange(e)))
    out = []
    for i, x in enumerate(bp):
        if abs(x) < 1e-12:
            continue
        step = 1 if x > 0 else -1
        j = i + step
        out.append((x, bp[i - step], bp[j] if 0 <= j < len(bp) else None))
    return out


def _ramp_parts(c, ref, plan, tab, e, grid, check):
    """Parts of the increment of surface ``e`` in ``c``, one per table breakpoint ``e_k``.

    The tables are linear in the deflection between breakpoints, so the increment (zero at
    zero deflection) is exactly ``sum_k G_k(alpha, beta) r_k(e)`` with the ramps
    ``r_k = clamp(e, 0, e_k)`` of the non-zero breakpoints and ``G_k`` the change of slope at
    ``e_k`` (outer slope 0 at the edge of the range). Each ``G_k * |e_k|`` is identified as a
    function of (alpha, beta) like the static parts; the model uses the smooth ramp (the
    deflection held, C2, to :func:`_ramp_box`), so the increment is smooth with rounded
    bends at the breakpoints. A plain polynomial in the deflection cannot follow the V-shaped
    (bend at 0) and large increments of the GTM's aileron and rudder tables at alpha 60-85 deg.
    """
    (a, b), (ca, cb) = grid, check
    name = e.name

    def g(aa, bb, corner, inner, outer):
        def slope(x0, x1):
            z1 = tab(c, alpha=aa, beta=bb, **{name: np.full(aa.shape, x1)})
            z0 = tab(c, alpha=aa, beta=bb, **{name: np.full(aa.shape, x0)})
            return (z1 - z0) / (x1 - x0)

        out = slope(inner, corner)
        if outer is not None:
            out = out - slope(corner, outer)
        return out * abs(corner)

    corners = _ramp_corners(ref, c, e, plan)
    sign = None
    if name in plan.ramp_mirror:
        sign = -1.0 if c in {"CY", "Cl", "Cn", "CC"} else 1.0
        pos = [k for k in corners if k[0] > 0]
        neg = {round(k[0], 12): k for k in corners if k[0] < 0}
        for corner, inner, outer in pos:
            mirror = neg.get(round(-corner, 12))
            if mirror is None or (mirror[1], mirror[2]) != (
                -inner,
                None if outer is None else -outer,
            ):
                raise ValueError(f"{c}.{name}: breakpoints not symmetric at {corner / D:g} deg")
            z = g(a, b, corner, inner, outer)
            zm = g(a, -b, *mirror)  # the mirror corner at -beta, times -sign, equals z
            tol = 1e-9 * max(float(np.max(np.abs(z))), 1e-12)
            if float(np.max(np.abs(z + sign * zm))) > tol:
                raise ValueError(f"{c}.{name}: table not mirror-symmetric at {corner / D:g} deg")
        corners = pos
    parts = []
    for corner, inner, outer in corners:
        label = f"{name}{corner / D:+.0f}" if sign is None else f"{name}+-{corner / D:.0f}"
        parts.append((label, {"alpha": a, "beta": b, "z": g(a, b, corner, inner, outer)},
                      {"alpha": ca, "beta": cb, "z": g(ca, cb, corner, inner, outer)},
                      ["alpha", "beta"], {"alpha": plan.static_alpha_order,
                                          "beta": plan.ramp_beta_order}, None,
                      (name, corner, sign, outer is None)))  # fmt: skip
    return parts


def _ramp_components(comp, surface: str, corner: float, sign: float | None, edge: bool) -> list:
    """The model's components of one fitted corner: :func:`_with_ramp`, or for a mirrored
    surface (``sign`` not None) :func:`_mirrored_ramp`."""
    if sign is None:
        return [_with_ramp(comp, surface, corner, edge)]
    return _mirrored_ramp(comp, surface, corner, sign, edge)


def _split_pieces(comp, keep) -> list[list]:
    """The terms of each piece (one list for a polynomial) for which ``keep(term)``."""
    pieces = [comp.terms] if isinstance(comp, PolynomialComponent) else comp.pieces
    return [[t for t in p if keep(t)] for p in pieces]


def _with_pieces(comp, pieces: list[list], name: str):
    if isinstance(comp, PolynomialComponent):
        return comp.model_copy(update={"terms": pieces[0], "name": name})
    return comp.model_copy(update={"pieces": pieces, "name": name})


def _mirrored_ramp(comp, surface: str, corner: float, sign: float, edge: bool) -> list:
    """Corners ``+-corner`` of a mirror-symmetric table from the fit ``G`` of the positive one.

    The mirror corner is ``G_-(alpha, beta) = -sign G(alpha, -beta)``, so with ``G = E + O``
    (even and odd in beta) ``G r_+ + G_- r_- = P sat + Q (r_+ - r_-)``, ``sat = r_+ + r_-``
    the deflection held to ``+-corner``, and ``(P, Q) = (E, O)`` for a lateral coefficient
    (``sign`` -1), ``(O, E)`` for a longitudinal one. Exact; up to three components.
    """
    c = abs(corner)
    with_sat = 0 if sign < 0 else 1  # beta parity of the terms that go with sat

    def parity(t):
        return t.powers.get("beta", 0) % 2

    p_pieces = _split_pieces(comp, lambda t: parity(t) == with_sat)
    q_pieces = _split_pieces(comp, lambda t: parity(t) != with_sat)
    out = []
    if any(p_pieces):
        sat = _with_ramp(_with_pieces(comp, p_pieces, f"{comp.name}sat"), surface, c)
        mm = 0.0 if edge else SATURATION_MARGIN_RAMP * 2 * c  # as _ramp_box
        _RAMP_HOLDS[sat.name] = {surface: (-c + mm, c - mm)}
        out.append(sat)
    if any(q_pieces):
        qp = _with_pieces(comp, q_pieces, f"{comp.name}pos")
        neg = [[t.model_copy(update={"coefficient": -t.coefficient}) for t in p] for p in q_pieces]
        qn = _with_pieces(comp, neg, f"{comp.name}neg")
        out += [_with_ramp(qp, surface, c, edge), _with_ramp(qn, surface, -c, edge)]
    return out


def _with_ramp(comp, surface: str, corner: float, edge: bool = False):
    """``comp * r(e)``: every term times the deflection (held to the ramp's range), divided by
    ``|corner|`` (``comp`` was fitted to ``G * |corner|``)."""
    k = 1.0 / abs(corner)

    def terms(ts):
        return [Monomial(coefficient=t.coefficient * k, powers={**t.powers, surface: 1})
                for t in ts]  # fmt: skip

    if isinstance(comp, PolynomialComponent):
        out = comp.model_copy(update={"terms": terms(comp.terms)})
    else:
        out = comp.model_copy(update={"pieces": [terms(p) for p in comp.pieces]})
    _RAMP_HOLDS[out.name] = {surface: _ramp_box(corner, edge)}
    return out


def _parts(c, ref, plan, tab, uses, surfaces, rng):
    """(label, training data, check data, inputs, max orders, seed) of each part of ``c``."""
    a0, a1 = plan.alpha
    b0, b1 = plan.beta

    def lin(lo, hi, step):
        return np.linspace(lo, hi, int(round((hi - lo) / step)) + 1)

    A, Ac = lin(a0, a1, plan.alpha_steps[0] * D), lin(a0, a1, plan.alpha_steps[1] * D)
    B, Bc = lin(b0, b1, 1.0 * D), lin(b0, b1, 2.0 * D)
    lat = c in {"CY", "Cl", "Cn", "CC"}
    used = uses.get(c, set())
    nck = 4000
    a, b = _grid(A, B)
    ca, cb = rng.uniform(a0, a1, nck), rng.uniform(b0, b1, nck)
    # the ramp corners' (alpha, beta) functions: the table's alpha and beta breakpoints are on
    # this 1-deg x 2-deg grid (the static part uses 0.5 x 1 deg; ``alpha_steps``)
    grid2, check2 = _grid(Ac, Bc), (ca, cb)
    out = [("static", {"alpha": a, "beta": b, "z": tab(c, alpha=a, beta=b)},
            {"alpha": ca, "beta": cb, "z": tab(c, alpha=ca, beta=cb)},
            ["alpha", "beta"], {"alpha": plan.static_alpha_order, "beta": plan.static_beta_order},
            "beta" if lat else None)]  # fmt: skip
    for e in surfaces:
        if e.name not in used:
            continue
        if e.name in plan.ramps or f"{c}.{e.name}" in plan.ramps:
            out.extend(_ramp_parts(c, ref, plan, tab, e, grid2, check2))
            continue
        e0, e1 = plan.erange(e)
        E = lin(e0, e1, 2.0 * D)
        a, b, d = _grid(Ac, Bc, E)
        z = tab(c, alpha=a, beta=b, **{e.name: d}) - tab(c, alpha=a, beta=b)
        ca, cb = rng.uniform(a0, a1, nck), rng.uniform(b0, b1, nck)
        cd = rng.uniform(e0, e1, nck)
        cz = tab(c, alpha=ca, beta=cb, **{e.name: cd}) - tab(c, alpha=ca, beta=cb)
        out.append((e.name, {"alpha": a, "beta": b, e.name: d, "z": z},
                    {"alpha": ca, "beta": cb, e.name: cd, "z": cz},
                    ["alpha", "beta", e.name],
                    {"alpha": 6,
                     "beta": plan.effector_beta_orders.get(e.name, plan.effector_beta_order),
                     e.name: plan.effector_orders.get(e.name, 3)},
                    e.name))  # fmt: skip
    for r, (r0, r1) in plan.rates.items():
        if r not in used:
            continue
        R = np.linspace(r0, r1, 21)
        if plan.rate_breakpoint_grid:
            bp = _table_breakpoints(ref, c, r, r0, r1)
            R = np.union1d(R, np.concatenate([bp, 0.5 * (bp[1:] + bp[:-1])]))
        a, rr = _grid(A, R)
        z = tab(c, alpha=a, **{r: rr}) - tab(c, alpha=a)
        ca, cr = rng.uniform(a0, a1, nck), rng.uniform(r0, r1, nck)
        cz = tab(c, alpha=ca, **{r: cr}) - tab(c, alpha=ca)
        out.append((r, {"alpha": a, r: rr, "z": z}, {"alpha": ca, r: cr, "z": cz},
                    ["alpha", r], {"alpha": 6, r: plan.rate_order}, r))  # fmt: skip
    return out


def build(
    plan: Plan, rng: np.random.Generator, verbose: bool = True, only: tuple[str, ...] = ()
) -> tuple[AircraftSpec, dict]:
    """Identify every coefficient of ``plan``; returns the new spec and fit statistics.

    ``only``: identify just these coefficients (a short build to iterate on a plan); the
    others, and the damage increments, are the reference's own (tables), so the file is a
    diagnostic, not a shipped model.
    """
    ref = reference_spec(plan)
    tab = TableModel(ref)
    axes = ref.aerodynamics.axes
    uses: dict[str, set[str]] = {}
    for c, comps in ref.aerodynamics.coefficients.items():
        uses[c] = set().union(*(comp.input_names() for comp in comps)) if comps else set()
    surfaces = [e for e in ref.effectors if e.unit == "angle"]
    new_coefs: dict[str, list] = {}
    stats: dict[str, dict] = {}
    for c in COEFFICIENTS[axes]:
        coef_rms = _rms(tab(c, **_box_points(plan, surfaces, rng, N_CHECK)))
        if only and c not in only:
            stats[c] = {"components": {}, "_rms": coef_rms}
            continue
        comps, detail = [], {}
        for part in _parts(c, ref, plan, tab, uses, surfaces, rng):
            label, data, check, inputs, orders, seed = part[:6]
            ramp = part[6] if len(part) > 6 else None  # (surface, corner, mirror sign, edge)
            default = (
                plan.ramp_budgets.get(f"{c}.{ramp[0]}", plan.ramp_budget_percent)
                if ramp
                else plan.budget_percent
            )
            budget = plan.budgets.get(f"{c}.{label}", default) / 100 * coef_rms
            fplan = (
                plan
                if ramp is None
                else dataclasses.replace(
                    plan,
                    max_piece_terms=plan.ramp_piece_caps.get(
                        f"{c}.{ramp[0]}", plan.ramp_piece_terms
                    ),
                    part_centers={},
                    blend_centers=plan.ramp_centers or plan.blend_centers,
                    trim_alpha_max=plan.ramp_trim_alphas.get(
                        f"{c}.{ramp[0]}", plan.ramp_trim_alpha
                    ),
                    trim_budget_factor=plan.ramp_trim_factors.get(f"{c}.{ramp[0]}", 1.0),
                )
            )
            share = _rms(check["z"])
            if share < 1e-9 * max(coef_rms, 1e-300):
                continue
            if label != "static" and share <= budget:
                detail[label] = {"kind": "dropped", "terms": 0,
                                 "error_percent": round(100 * share / coef_rms, 3)}  # fmt: skip
                continue
            t0 = time.perf_counter()
            if c in plan.relative_floor:
                ref_static = np.abs(tab(c, alpha=data["alpha"], beta=data.get("beta", 0.0)))
                wr = 1.0 / (ref_static + plan.relative_floor[c]) ** 2
                data = {**data, "_w": wr / wr.mean()}
            comp, err, kind = _fit(data, check, inputs, orders, seed, budget, fplan,
                                   label=f"{c}_{label}")  # fmt: skip
            new = [comp] if ramp is None else _ramp_components(comp, *ramp)
            comps.extend(new)
            detail[label] = {"kind": kind, "terms": sum(_n_terms(k) for k in new),
                             "error_percent": round(100 * err / coef_rms, 3)}  # fmt: skip
            nt = sum(_n_terms(k) for k in new)
            if verbose:
                print(f"    {c} {label:9s} share {100 * share / coef_rms:6.2f} %  {kind:10s} "
                      f"{nt:3d} terms  error {100 * err / coef_rms:5.2f} %  "
                      f"({time.perf_counter() - t0:.1f} s)", flush=True)  # fmt: skip
        new_coefs[c] = comps
        stats[c] = {"components": detail, "_rms": coef_rms}
    damage = [] if only else _fit_damage(ref, plan, stats, rng, verbose)
    box = {"alpha": list(plan.alpha), "beta": list(plan.beta), **{k: list(v) for k, v in
           plan.rates.items()}, **{e.name: list(plan.erange(e)) for e in surfaces}}  # fmt: skip
    data = ref.to_dict()
    dbox = {**box, "alpha": list(plan.damage_alpha), "beta": list(plan.damage_beta)}
    data["damage"] = _damage_dicts(damage, dbox, plan.hold) if not only else data.get("damage", [])
    data["name"] = plan.name
    data["description"] = plan.description
    data["units"] = {"system": "US", "angles": "rad"}
    aero = data["aerodynamics"]
    aero["coefficients"] = {c: v for c, v in aero["coefficients"].items() if only and c not in only}
    for c, comps in new_coefs.items():
        aero["coefficients"][c] = [_component_dict(comp, box, plan.hold) for comp in comps]
    data["provenance"] = (
        f"Identified by upsetlab scripts/build_models.py from the reference model "
        f"'{ref.name}' ({ref.provenance.splitlines()[0] if ref.provenance else ''})"
    )
    spec = AircraftSpec.from_dict(data)
    stats_all = evaluate(spec, ref, plan, np.random.default_rng(SEED + 1))
    for c in stats:
        stats[c].pop("_rms", None)
        stats[c].update(stats_all[c])
    n_damage = sum(_n_terms(k) for d in damage for cs in d["coefficients"].values() for k in cs)
    return spec, {
        "box": box,
        "coefficients": stats,
        "damage_terms": n_damage,
        "damage": {} if only else evaluate_damage(spec, ref, plan, np.random.default_rng(SEED + 2)),
    }


# ------------------------------------------------------------------------------------------
# damage increments
# ------------------------------------------------------------------------------------------
def _damage_grid(names, plan: Plan, surfaces, rng, n_check: int = 3000):
    """Training grid and random check points over the box for the inputs ``names``."""
    axes, check = [], {}
    for nm in names:
        if nm == "alpha":
            lo, hi, step = *plan.alpha, 1.0 * D
        elif nm == "beta":
            lo, hi, step = *plan.beta, 2.0 * D
        elif nm in plan.rates:
            lo, hi = plan.rates[nm]
            step = (hi - lo) / 14
        else:
            e = next(e for e in surfaces if e.name == nm)
            lo, hi, step = *plan.erange(e), 2.0 * D
        axes.append(np.linspace(lo, hi, int(round((hi - lo) / step)) + 1))
        check[nm] = rng.uniform(lo, hi, n_check)
    return dict(zip(names, _grid(*axes), strict=True)), check


def _fit_damage(ref: AircraftSpec, plan: Plan, stats: dict, rng, verbose: bool) -> list[dict]:
    """Each damage case's increments, component by component (MOF, blended in alpha)."""
    import dataclasses

    surfaces = [e for e in ref.effectors if e.unit == "angle"]
    dplan = dataclasses.replace(plan, piece_terms={}, max_terms=plan.damage_max_terms,
                                alpha=plan.damage_alpha, beta=plan.damage_beta,
                                blend_centers=[0.0], part_centers={}, blend2={},
                                force_blend=())  # fmt: skip
    out = []
    rms_damage = {}
    if plan.damage_budget_reference == "damage":
        tab = TableModel(ref)
        pts = _box_points(dplan, surfaces, np.random.default_rng(SEED + 3), N_CHECK)
        rms_damage = {c: _rms(tab(c, **pts)) for c in stats}
    elif plan.damage_budget_reference != "box":
        raise ValueError(f"damage_budget_reference: {plan.damage_budget_reference!r} "
                         "(expected 'box' or 'damage')")  # fmt: skip
    for case in ref.damage:
        coefs: dict[str, list] = {}
        for c, comps in case.coefficients.items():
            coef_rms = rms_damage.get(c, stats[c]["_rms"])
            budget = plan.damage_budget_percent / 100 * coef_rms
            fitted = []
            for k, comp in enumerate(comps):
                names = sorted(comp.input_names(), key=lambda nm: (nm != "alpha", nm))
                data, check = _damage_grid(names, dplan, surfaces, rng)
                data["z"] = np.broadcast_to(comp.evaluate(NUMPY, data), data[names[0]].shape)
                check["z"] = np.broadcast_to(comp.evaluate(NUMPY, check),
                                             check[names[0]].shape)  # fmt: skip
                share = _rms(check["z"])
                if share <= budget:
                    continue
                orders = {nm: 6 if nm == "alpha" else (4 if nm == "beta" else plan.rate_order
                          if nm in plan.rates else 4) for nm in names}  # fmt: skip
                seed = next((nm for nm in names if nm in plan.rates or nm in
                             {e.name for e in surfaces}), None)  # fmt: skip
                label = f"{c}_damage_{case.name}_{k}"
                if "alpha" in names:
                    fit, err, kind = _fit(data, check, names, orders, seed, budget, dplan, label)
                else:
                    res = _mof_budget(data, names, orders, seed, budget, dplan.max_terms, dplan)
                    fit, kind = res.to_component(name=label, validity=None), "polynomial"
                    err = _error(fit, check)
                fitted.append(fit)
                if verbose:
                    print(f"    damage {case.name} {c} [{','.join(names)}] share "
                          f"{100 * share / coef_rms:5.2f} %  {kind:10s} {_n_terms(fit):3d} terms "
                          f"error {100 * err / coef_rms:5.2f} %", flush=True)  # fmt: skip
            if fitted:
                coefs[c] = fitted
        out.append({"name": case.name, "description": case.description,
                    "fraction": case.fraction, "coefficients": coefs})  # fmt: skip
    return out


def _damage_dicts(damage: list[dict], box: dict, hold: str = "tanh") -> list[dict]:
    out = []
    for case in damage:
        coefs = {}
        for c, comps in case["coefficients"].items():
            coefs[c] = [_component_dict(comp, box, hold) for comp in comps]
        out.append({**case, "coefficients": coefs})
    return out


def evaluate_damage(spec: AircraftSpec, ref: AircraftSpec, plan: Plan, rng, n: int = 5000):
    """Rms error of each damage case's total increment over the damage box, % of the base
    coefficient's rms there."""
    import dataclasses

    surfaces = [e for e in ref.effectors if e.unit == "angle"]
    pts = _box_points(dataclasses.replace(plan, alpha=plan.damage_alpha, beta=plan.damage_beta),
                      surfaces, rng, n)  # fmt: skip
    env = {k: np.zeros(n) for k in list(FLIGHT_INPUTS) + [e.name for e in ref.effectors]}
    env.update(pts)
    tab = TableModel(ref)
    out = {}
    for case in ref.damage:
        mine = next(d for d in spec.damage if d.name == case.name)
        row = {}
        for c in COEFFICIENTS[ref.aerodynamics.axes]:
            rms = _rms(tab(c, **pts))

            def total(cs, c=c):
                return sum((np.broadcast_to(k.evaluate(NUMPY, env), (n,))
                            for k in cs.coefficients.get(c, [])), np.zeros(n))  # fmt: skip

            zt, zp = total(case), total(mine)
            row[c] = {"share_percent": 100 * _rms(zt) / rms,
                      "error_percent": 100 * _rms(zp - zt) / rms}  # fmt: skip
        out[case.name] = row
    return out


def evaluate(spec: AircraftSpec, ref: AircraftSpec, plan: Plan, rng, n: int = N_CHECK) -> dict:
    """Whole-coefficient error (% of rms) and conditioning on random points of the box."""
    surfaces = [e for e in ref.effectors if e.unit == "angle"]
    pts = _box_points(plan, surfaces, rng, n)
    tab, fitted = TableModel(ref), TableModel(spec)
    out = {}
    for c in COEFFICIENTS[ref.aerodynamics.axes]:
        zt, zp = tab(c, **pts), fitted(c, **pts)
        rms = _rms(zt)
        mag = fitted.magnitude(c, **pts)
        out[c] = {"rms": rms, "error_percent": 100 * _rms(zp - zt) / max(rms, 1e-12),
                  "conditioning": float(np.max(mag) / max(rms, 1e-12)),
                  "terms": sum(_n_terms(k) for k in spec.aerodynamics.coefficients[c])}  # fmt: skip
    return out


def fidelity(spec: AircraftSpec, plan: Plan) -> dict:
    """Trims (and their eigenvalues) and the level branch in V of ``spec`` against the tables
    (:mod:`upsetlab.ident.fidelity`, :mod:`upsetlab.bifurcation.fidelity`)."""
    from upsetlab.bifurcation.fidelity import branch_comparison
    from upsetlab.ident.fidelity import trim_comparison
    from upsetlab.model.compiled import compile_model

    ref = compile_model(reference_spec(plan))
    model = compile_model(spec)
    tc = trim_comparison(model, ref)
    trims = tc.summary()
    speeds = [r["V"] for r in tc.converged_rows()]
    trims.update(power=tc.power, v_min=min(speeds), v_max=max(speeds))
    bc = branch_comparison(model, ref)
    lower = 40.0 if "thrust" in ref.controls else 120.0  # branch_comparison's default range
    branch = {}
    for kind, label, key in (("actuator-limit", "thrust max", "thrust limit"),
                             ("endpoint", "endpoint", "end")):  # fmt: skip
        pa = [p["mu"] for p in bc.points_a if p["kind"] == kind and p["label"] == label]
        pb = [p["mu"] for p in bc.points_b if p["kind"] == kind and p["label"] == label]
        if kind == "endpoint":  # the start is an endpoint too: the far end, if short of the range
            pa, pb = [min(pa)] if pa else [], [min(pb)] if pb else []
            if pa and pb and min(pa[0], pb[0]) <= lower + 1e-6:
                continue
        if pa and pb:
            branch[key] = (pb[0], pa[0])
    return {"trims": trims, "branch": branch, "start": float(bc.motion["V"])}


_BLEND_WORDS = {
    "gaussian": [
        "nonlinear for one polynomial are Gaussian-blended in alpha (pieces fitted in alpha-c_i)."
    ],
    "compact": [
        "nonlinear for one polynomial are blended in alpha with weights of compact support (two",
        "pieces count at any alpha; pieces fitted in alpha-c_i).",
    ],
}


def header(plan: Plan, stats: dict, seconds: float) -> str:
    box = stats["box"]
    total = sum(s["terms"] for s in stats["coefficients"].values())
    lines = [
        f"{plan.description}, alpha {plan.alpha[0] / D:g}..{plan.alpha[1] / D:g} deg, beta "
        f"+-{plan.beta[1] / D:g} deg",
        "",
        "GENERATED FILE - do not edit. Regenerate with: python scripts/build_models.py "
        f"{plan.name}   (about {seconds:.0f} s)",
        f"Identified from the reference table model '{plan.name}-tables' (data in ../shared/data,",
        "not copied here) by multivariate orthogonal functions (upsetlab.ident.mof, forward",
        "selection, fewest terms meeting an error budget per part); parts the stall makes too",
        *_BLEND_WORDS[plan.blend],
        *(
            [
                f"Increments of {', '.join(plan.ramps)}: one part per table breakpoint (label",
                "surface+-deg): a function of (alpha, beta) times the deflection held to 0..it",
                *(
                    [
                        f"({', '.join(plan.ramp_mirror)}: the tables are mirror-symmetric; "
                        "the positive corner is fitted,",
                        "the negative one is its mirror image, label surface+-deg).",
                    ]
                    if plan.ramp_mirror
                    else ["."]
                ),
                f"Plan: budget {plan.budget_percent:g} % per part (ramp corners "
                f"{plan.ramp_budget_percent:g} %, caps {plan.ramp_piece_terms} terms per piece),",
                *textwrap.wrap(
                    "budgets (%): "
                    + ", ".join(
                        f"{k} {v:g}" for k, v in {**plan.budgets, **plan.ramp_budgets}.items()
                    )
                    + "; piece caps: "
                    + ", ".join(f"{k} {v}" for k, v in plan.ramp_piece_caps.items())
                    + (
                        f"; below alpha {math.degrees(plan.ramp_trim_alpha):g} deg, of the "
                        "corner budget: "
                        + ", ".join(f"{k} {v:g}" for k, v in plan.ramp_trim_factors.items())
                        if plan.ramp_trim_factors
                        else ""
                    )
                    + (
                        "; always blended in alpha: " + ", ".join(plan.force_blend)
                        if plan.force_blend
                        else ""
                    ),
                    width=96,
                    initial_indent="  ",
                    subsequent_indent="  ",
                ),
            ]
            if plan.ramps
            else []
        ),
        "Validity box (rad; rates non-dimensional): "
        + ", ".join(f"{k} [{v[0]:.4g}, {v[1]:.4g}]" for k, v in box.items()),
        f"Fit error of each coefficient vs the tables on {N_CHECK:,} random points of the box",
        "(every input varied; rms error, % of the rms coefficient), terms, and conditioning",
        "(max sum|terms| / rms coefficient):",
    ]
    for c, s in stats["coefficients"].items():
        kinds = ", ".join(f"{k}:{v['kind'][0]}{v['terms']}" for k, v in s["components"].items()
                          if v["kind"] != "dropped")  # fmt: skip
        lines.append(f"  {c}: {s['error_percent']:.2f} %, {s['terms']} terms, "
                     f"cond {s['conditioning']:.0f}  ({kinds})")  # fmt: skip
    dmg = stats.get("damage") or {}
    if dmg:
        lines.append(
            "Damage increments (fraction parameter damage.<name>), identified over alpha "
            f"{plan.damage_alpha[0] / D:g}..{plan.damage_alpha[1] / D:g} deg, beta "
            f"+-{plan.damage_beta[1] / D:g} deg (inputs held there); rms error of each"
        )
        lines.append("case's total increment there, % of the rms coefficient (its share):")
        for name, row in dmg.items():
            lines.append(
                f"  {name}: "
                + ", ".join(
                    f"{c} {v['error_percent']:.2f} ({v['share_percent']:.1f})"
                    for c, v in row.items()
                )
            )
        lines.append(f"  ({stats.get('damage_terms', 0)} terms in all damage increments)")
    fid = stats.get("fidelity")
    if fid:
        t, b = fid["trims"], fid["branch"]
        lines.append(
            f"Trims vs the tables ({t['converged']} of {t['cases']} cases trimmed on both, "
            f"level/climb/turn {t['v_min']:g}-{t['v_max']:g} ft/s): max |d alpha| "
            f"{t['max_d_alpha_deg']:.2f} deg, {t['power']} {t['max_d_power_percent']:.1f} %,"
        )
        lines.append(
            f"  elevator {t['max_d_elevator_deg']:.2f} deg; eigenvalue error |dl|/(|l|+0.05) "
            f"median {100 * t['eig_err_median']:.1f} %, 90th percentile "
            f"{100 * t['eig_err_p90']:.1f} %."
        )
        if b:
            lines.append(
                f"Level branch in V from {fid['start']:g} ft/s (tables / model): "
                + "; ".join(f"{k} {v[0]:.2f} / {v[1]:.2f} ft/s" for k, v in b.items())
            )
    lines.append(f"Total {total} terms. Mass, geometry, effectors and engines as in the reference")
    lines.append("model; sign conventions and limits as there (see its provenance).")
    return "\n".join(lines)


def _option(argv: list[str], flag: str) -> tuple[list[str], list[str]]:
    """Values of every ``flag VALUE`` in ``argv``, and ``argv`` without them."""
    values, rest, i = [], [], 0
    while i < len(argv):
        if argv[i] == flag:
            if i + 1 >= len(argv):
                raise SystemExit(f"{flag}: a value is expected")
            values.append(argv[i + 1])
            i += 2
        else:
            rest.append(argv[i])
            i += 1
    return values, rest


def _plan_override(plan: Plan, text: str) -> Plan:
    """``plan`` with one field replaced: ``FIELD=VALUE``, VALUE a Python literal (numbers in
    the plan's units: angles in rad; ``deg(x)`` is not parsed)."""
    import ast

    key, sep, value = text.partition("=")
    names = {f.name for f in dataclasses.fields(Plan)}
    if not sep or key not in names:
        raise SystemExit(f"--set {text!r}: expected FIELD=VALUE with FIELD one of {sorted(names)}")
    try:
        val = ast.literal_eval(value)
    except (ValueError, SyntaxError) as exc:
        raise SystemExit(f"--set {key}: {value!r} is not a Python literal ({exc})") from None
    if isinstance(getattr(plan, key), tuple) and isinstance(val, list):
        val = tuple(val)
    if isinstance(getattr(plan, key), dict) and isinstance(val, dict):
        val = {**getattr(plan, key), **val}  # merged into the plan's own entries
    return dataclasses.replace(plan, **{key: val})


def main(argv: list[str]) -> int:
    """``[NAME...] [--out DIR] [--only CX,CY] [--set FIELD=VALUE]...``

    ``--only``: identify just those coefficients (the others stay the reference's tables,
    no damage): a short build to iterate on a plan. ``--set``: replace a plan field (dict
    fields are merged), e.g. ``--set ramp_budget_percent=3.0``. Both write a diagnostic file;
    use ``--out`` with them.
    """
    out = OUT
    outs, argv = _option(argv, "--out")
    onlys, argv = _option(argv, "--only")
    sets, argv = _option(argv, "--set")
    only = tuple(c for o in onlys for c in o.split(",") if c)
    if outs:
        out = Path(outs[-1])
    elif only or sets:
        raise SystemExit("--only / --set build diagnostic files: give --out DIR")
    names = argv or list(SHIPPED)
    unknown = [n for n in names if n not in PLANS]
    if unknown:
        raise SystemExit(f"{unknown[0]}: no such plan (expected one of {sorted(PLANS)})")
    if not outs and any(n not in SHIPPED for n in names):
        raise SystemExit(
            "a plan that is not a shipped model builds a diagnostic file: give --out DIR"
        )
    for name in names:
        plan = PLANS[name]
        for text in sets:
            plan = _plan_override(plan, text)
        rng = np.random.default_rng(SEED)
        t = time.perf_counter()
        spec, stats = build(plan, rng, only=only)
        dt = time.perf_counter() - t
        if not only:
            stats["fidelity"] = fidelity(spec, plan)
        path = spec.save(out / f"{name}.yaml", header=header(plan, stats, dt))
        print(f"{name}: wrote {path} in {dt:.1f} s (build time)")
        for c, s in stats["coefficients"].items():
            print(f"  {c}: {s['error_percent']:.2f} % of rms {s['rms']:.4g}, {s['terms']} terms, "
                  f"conditioning {s['conditioning']:.3g}")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
