"""Dryden continuous turbulence (MIL-F-8785C / MIL-HDBK-1797), seeded and reproducible.

The six gust components (``u_g v_g w_g`` in ft/s and ``p_g q_g r_g`` in rad/s, in the
turbulence frame aligned with the aircraft's x axis) are the outputs of the Dryden shaping
filters driven by unit white noise. With ``a = L / V`` the filters are

* ``H_u(s) = sigma_u sqrt(2 a_u) / (1 + a_u s)``
* ``H_v(s) = sigma_v sqrt(a_v) (1 + sqrt(3) a_v s) / (1 + a_v s)^2`` (and ``H_w`` alike)
* ``H_p(s) = sigma_w sqrt(0.8 pi / (V L_w)) (pi L_w / (4 b))^(1/6) / (1 + 4 b s / (pi V))``
* ``H_q(s) = (s / V) / (1 + 4 b s / (pi V)) H_w(s)``,
  ``H_r(s) = -(s / V) / (1 + 3 b s / (pi V)) H_v(s)``

so that the one-sided power spectra ``Phi(omega) = |H(j omega)|^2 / pi`` (``omega`` in rad/s,
``int_0^inf Phi d omega = sigma^2``) are the MIL-F-8785C forms, e.g.
``Phi_w = sigma_w^2 L_w / (pi V) (1 + 3 (L_w omega / V)^2) / (1 + (L_w omega / V)^2)^2``.
(MIL-HDBK-1797 writes the same spectra with half the lateral and vertical scale lengths and
twice the factor inside; it is the same random process.)

Sampling is exact: each filter is a linear state-space system whose state is advanced over a
step ``dt`` by ``exp(A dt)`` and a Gaussian increment with the exact covariance
``Q = int_0^dt exp(A s) B B^T exp(A^T s) ds`` (Van Loan's method), so the samples have the
continuous process's statistics at any step (no Euler error, no dependence of the variance
on ``dt``), and the same seed gives the same gusts.

Intensities and scale lengths follow MIL-F-8785C: below 1000 ft ``sigma_w = 0.1 W20``,
``sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4``, ``L_w = h``,
``L_u = L_v = h / (0.177 + 0.000823 h)^1.2``; above 2000 ft ``L = 1750`` ft and ``sigma`` from
the probability-of-exceedance curves (Figure 7 of the specification); in between both are
interpolated linearly in altitude. ``W20`` (wind speed at 20 ft) is 15, 30 and 45 kt for
light, moderate and severe turbulence, which use exceedance probabilities 1e-2, 1e-3, 1e-5.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.linalg import expm

from upsetlab.errors import InputError

KT = 1.6878098571011957  # ft/s per knot

#: Altitudes (ft) of the MIL-F-8785C Figure 7 curves.
POE_ALTITUDES = np.array(
    [500, 1750, 3750, 7500, 15000, 25000, 35000, 45000, 55000, 65000, 75000, 80000], dtype=float
)
#: Exceedance probability of each curve of Figure 7.
POE_PROBABILITIES = (2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6)
#: RMS turbulence intensity (ft/s), one row per curve of Figure 7, against POE_ALTITUDES.
POE_SIGMA = np.array(
    [
        [3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0],
        [8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0],
        [11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1],
        [15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1],
        [18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2],
    ]
)
#: Named severities: (wind speed at 20 ft in ft/s, exceedance probability).
SEVERITIES = {
    "light": (15.0 * KT, 1e-2),
    "moderate": (30.0 * KT, 1e-3),
    "severe": (45.0 * KT, 1e-5),
}
COMPONENTS = ("u_g", "v_g", "w_g", "p_g", "q_g", "r_g")


@dataclass(frozen=True)
class DrydenParameters:
    """Intensities (ft/s) and scale lengths (ft) of the Dryden forms at one altitude."""

    sigma_u: float
    sigma_v: float
    sigma_w: float
    L_u: float
    L_v: float
    L_w: float

    def to_dict(self) -> dict[str, float]:
        """Plain data."""
        return dict(self.__dict__)


def _poe_sigma(probability: float, altitude: float) -> float:
    """Figure 7 intensity at an exceedance probability, interpolated in log10(probability)."""
    logs = -np.log10(POE_PROBABILITIES)
    rows = np.array([np.interp(altitude, POE_ALTITUDES, r) for r in POE_SIGMA])
    return float(np.interp(-math.log10(probability), logs, rows))


def dryden_parameters(
    altitude: float, *, w20: float | None = None, probability: float | None = None,
    severity: str | None = None,
) -> DrydenParameters:  # fmt: skip
    """MIL-F-8785C intensities and scale lengths at an altitude above ground.

    Parameters
    ----------
    altitude
        Height above ground, ft (values under 10 ft are taken as 10 ft, as the low-altitude
        forms need ``h > 0``).
    w20
        Wind speed at 20 ft, ft/s (sets the low-altitude intensities).
    probability
        Exceedance probability of the medium/high-altitude intensity (Figure 7 curves).
    severity
        ``"light"``, ``"moderate"`` or ``"severe"``: both of the above at once.

    Returns
    -------
    DrydenParameters
    """
    if severity is not None:
        if severity not in SEVERITIES:
            raise InputError(
                f"severity: {severity!r} is unknown (expected one of {', '.join(SEVERITIES)})"
            )
        w20_s, p_s = SEVERITIES[severity]
        w20 = w20_s if w20 is None else w20
        probability = p_s if probability is None else probability
    if w20 is None or probability is None:
        raise InputError("dryden_parameters: give severity, or both w20 and probability")
    if not (math.isfinite(w20) and w20 >= 0.0):
        raise InputError(f"w20: {w20!r} is not a wind speed >= 0 ft/s")
    if not (0.0 < probability < 1.0):
        raise InputError(f"probability: {probability!r} is not an exceedance probability in (0, 1)")
    if not (math.isfinite(altitude) and altitude >= 0.0):
        raise InputError(f"altitude: {altitude!r} is not a height above ground >= 0 ft")
    h = max(float(altitude), 10.0)

    def low(hh: float) -> DrydenParameters:
        k = 0.177 + 0.000823 * hh
        sw = 0.1 * w20
        su = sw / k**0.4
        lu = hh / k**1.2
        return DrydenParameters(su, su, sw, lu, lu, hh)

    def high(hh: float) -> DrydenParameters:
        s = _poe_sigma(probability, hh)
        return DrydenParameters(s, s, s, 1750.0, 1750.0, 1750.0)

    if h <= 1000.0:
        return low(h)
    if h >= 2000.0:
        return high(h)
    a, b = low(1000.0), high(2000.0)
    t = (h - 1000.0) / 1000.0
    return DrydenParameters(*((1 - t) * x + t * y for x, y in zip(
        a.__dict__.values(), b.__dict__.values(), strict=True)))  # fmt: skip


def _filters(par: DrydenParameters, V: float, b: float) -> list[tuple[np.ndarray, ...]]:
    """State-space (A, B, C) of the three independent chains: u; (v, r); (w, q); and p."""
    au, av, aw = par.L_u / V, par.L_v / V, par.L_w / V
    s3 = math.sqrt(3.0)

    def second(a: float, sigma: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        # sigma sqrt(a) (1 + s3 a s) / (1 + a s)^2 in controllable form
        A = np.array([[0.0, 1.0], [-1.0 / a**2, -2.0 / a]])
        B = np.array([[0.0], [1.0]])
        k = sigma * math.sqrt(a) / a**2
        C = np.array([[k, k * s3 * a]])
        return A, B, C

    # u: first order
    Au = np.array([[-1.0 / au]])
    Bu = np.array([[1.0]])
    Cu = np.array([[par.sigma_u * math.sqrt(2.0 * au) / au]])

    def with_rate(A, B, C, tau: float, sign: float):
        # rate gust = sign (s / V) / (1 + tau s) * y with y = C x: one more state z with
        # tau z' = -z + y' / V = -z + C (A x + B n) / V (the noise enters through C B, as the
        # second-order filters have relative degree one), output sign * z.
        n = A.shape[0]
        A2 = np.zeros((n + 1, n + 1))
        A2[:n, :n] = A
        A2[n, :n] = (C @ A).ravel() / (V * tau)
        A2[n, n] = -1.0 / tau
        B2 = np.vstack([B, (C @ B) / (V * tau)])
        C2 = np.zeros((2, n + 1))
        C2[0, :n] = C.ravel()
        C2[1, n] = sign
        return A2, B2, C2

    Av, Bv, Cv = second(av, par.sigma_v)
    Aw, Bw, Cw = second(aw, par.sigma_w)
    vr = with_rate(Av, Bv, Cv, 3.0 * b / (math.pi * V), -1.0)
    wq = with_rate(Aw, Bw, Cw, 4.0 * b / (math.pi * V), 1.0)
    tp = 4.0 * b / (math.pi * V)
    kp = par.sigma_w * math.sqrt(0.8 * math.pi / (V * par.L_w)) * (
        math.pi * par.L_w / (4.0 * b)) ** (1.0 / 6.0)  # fmt: skip
    Ap = np.array([[-1.0 / tp]])
    Bp = np.array([[1.0]])
    Cp = np.array([[kp / tp]])
    return [(Au, Bu, Cu), vr, wq, (Ap, Bp, Cp)]


def _discretize(A: np.ndarray, B: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """``exp(A dt)`` and the symmetric square root of the exact noise covariance (Van Loan).

    The symmetric root is continuous in the covariance (:func:`_symmetric_root`).
    """
    n = A.shape[0]
    M = np.zeros((2 * n, 2 * n))
    M[:n, :n] = -A
    M[:n, n:] = B @ B.T
    M[n:, n:] = A.T
    E = expm(M * dt)
    Phi = E[n:, n:].T
    Q = Phi @ E[:n, n:]
    Q = 0.5 * (Q + Q.T)
    return Phi, _symmetric_root(Q)


def _symmetric_root(S: np.ndarray) -> np.ndarray:
    """``U sqrt(w) U^T`` of a symmetric positive semi-definite ``S``: continuous in ``S``, unlike
    ``U sqrt(w)`` alone, whose columns take the signs eigh gives the eigenvectors (an ulp of
    airspeed can flip them, and the gust record with them)."""
    w, U = np.linalg.eigh(S)
    return (U * np.sqrt(np.clip(w, 0.0, None))) @ U.T


@dataclass
class Gusts:
    """Gust time histories: ``time`` (s) and the six components (ft/s, rad/s)."""

    time: np.ndarray
    channels: dict[str, np.ndarray]
    parameters: DrydenParameters
    airspeed: float
    wingspan: float
    seed: int | None
    info: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.channels[name]

    def to_dict(self) -> dict[str, Any]:
        """Plain data (arrays as lists)."""
        from upsetlab.results import jsonable

        return jsonable({
            "time": self.time, "channels": self.channels,
            "parameters": self.parameters.to_dict(), "airspeed": self.airspeed,
            "wingspan": self.wingspan, "seed": self.seed,
        })  # fmt: skip

    def to_dataframe(self):
        """A pandas DataFrame indexed by time."""
        import pandas as pd

        return pd.DataFrame(self.channels, index=pd.Index(self.time, name="time"))


@dataclass(frozen=True)
class DrydenTurbulence:
    """The Dryden turbulence field seen by an aircraft flying at airspeed ``V``.

    Parameters
    ----------
    severity
        ``"light"``, ``"moderate"`` or ``"severe"`` (sets ``w20`` and ``probability``), or
        None with both given.
    w20
        Wind speed at 20 ft, ft/s.
    probability
        Exceedance probability of the medium/high-altitude intensity.
    wingspan
        Span ``b`` of the aircraft, ft (the rotary gusts depend on it).
    """

    severity: str | None = "moderate"
    w20: float | None = None
    probability: float | None = None
    wingspan: float = 30.0

    def parameters(self, altitude: float) -> DrydenParameters:
        """Intensities and scale lengths at a height above ground (ft)."""
        return dryden_parameters(
            altitude, w20=self.w20, probability=self.probability, severity=self.severity
        )

    def generate(
        self, duration: float, dt: float, airspeed: float, altitude: float,
        seed: int | None = None,
    ) -> Gusts:  # fmt: skip
        """Sample the six gust components every ``dt`` over ``duration`` seconds.

        The filters are those of the given airspeed (ft/s) and height above ground (ft),
        held for the run (frozen-field hypothesis at the mean flight condition). The first
        sample is drawn from the stationary distribution, so the record has no start-up
        transient.

        Returns
        -------
        Gusts
        """
        if not (math.isfinite(airspeed) and airspeed > 0.0):
            raise InputError(f"airspeed: {airspeed!r} is not a positive speed in ft/s")
        if not (math.isfinite(dt) and dt > 0.0):
            raise InputError(f"dt: {dt!r} is not a positive step in s")
        if not (math.isfinite(duration) and duration >= 0.0):
            raise InputError(f"duration: {duration!r} is not a duration >= 0 s")
        if not (math.isfinite(self.wingspan) and self.wingspan > 0.0):
            raise InputError(f"wingspan: {self.wingspan!r} is not a positive span in ft")
        n = int(round(duration / dt)) + 1
        if n > 50_000_000:
            raise InputError(f"duration/dt: {n} samples is more than 5e7 (use a larger dt)")
        par = self.parameters(altitude)
        rng = np.random.default_rng(seed)
        out: list[np.ndarray] = []
        for A, B, C in _filters(par, float(airspeed), float(self.wingspan)):
            Phi, Lq = _discretize(A, B, dt)
            P = _stationary_covariance(A, B)
            x0 = _symmetric_root(P) @ rng.standard_normal(A.shape[0])
            noise = rng.standard_normal((n, A.shape[0]))
            out.append(_propagate(Phi, Lq, C, x0, noise))
        u, vr, wq, p = out
        ch = {
            "u_g": u[:, 0], "v_g": vr[:, 0], "w_g": wq[:, 0],
            "p_g": p[:, 0], "q_g": wq[:, 1], "r_g": vr[:, 1],
        }  # fmt: skip
        return Gusts(
            time=np.arange(n) * dt, channels=ch, parameters=par, airspeed=float(airspeed),
            wingspan=float(self.wingspan), seed=seed,
        )  # fmt: skip

    def spectrum(self, name: str, omega: np.ndarray, airspeed: float, altitude: float):
        """The specified one-sided power spectrum ``Phi(omega)`` of a component.

        ``omega`` in rad/s; units (ft/s)^2 or (rad/s)^2 per rad/s, ``int_0^inf Phi = sigma^2``.
        """
        par = self.parameters(altitude)
        V, b = float(airspeed), float(self.wingspan)
        w = np.asarray(omega, dtype=float)

        def lateral(sigma: float, L: float) -> np.ndarray:
            x = (L * w / V) ** 2
            return sigma**2 * L / (math.pi * V) * (1 + 3 * x) / (1 + x) ** 2

        if name == "u_g":
            return par.sigma_u**2 * 2 * par.L_u / (math.pi * V) / (1 + (par.L_u * w / V) ** 2)
        if name == "v_g":
            return lateral(par.sigma_v, par.L_v)
        if name == "w_g":
            return lateral(par.sigma_w, par.L_w)
        if name == "p_g":
            return (par.sigma_w**2 / (V * par.L_w) * 0.8 * (math.pi * par.L_w / (4 * b)) ** (1 / 3)
                    / (1 + (4 * b * w / (math.pi * V)) ** 2))  # fmt: skip
        if name == "q_g":
            return (w / V) ** 2 / (1 + (4 * b * w / (math.pi * V)) ** 2) * lateral(
                par.sigma_w, par.L_w)  # fmt: skip
        if name == "r_g":
            return (w / V) ** 2 / (1 + (3 * b * w / (math.pi * V)) ** 2) * lateral(
                par.sigma_v, par.L_v)  # fmt: skip
        raise InputError(
            f"component: {name!r} is unknown (expected one of {', '.join(COMPONENTS)})"
        )


def _propagate(Phi, Lq, C, x0, noise) -> np.ndarray:
    """Outputs ``y_k = C x_k`` of ``x_{k+1} = Phi x_k + Lq e_k`` from ``x_0 = x0``.

    The recursion runs as linear filters in compiled code (:func:`scipy.signal.lfilter`): each
    noise input through the transfer function ``C (zI - Phi)^-1 Lq[:, j]``, plus the free
    response ``C Phi^k x0``, which is the impulse response of ``(Phi, x0, C)`` one step early.
    """
    from scipy.signal import lfilter, ss2tf

    n = noise.shape[0]
    y = np.zeros((n, C.shape[0]))
    for j in range(Lq.shape[1]):
        num, den = ss2tf(Phi, Lq[:, j : j + 1], C, np.zeros((C.shape[0], 1)))
        for i in range(C.shape[0]):
            y[:, i] += lfilter(num[i], den, noise[:, j])
    num, den = ss2tf(Phi, x0[:, None], C, np.zeros((C.shape[0], 1)))
    impulse = np.zeros(n + 1)
    impulse[0] = 1.0
    for i in range(C.shape[0]):
        y[:, i] += lfilter(num[i], den, impulse)[1:]
    return y


def _stationary_covariance(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """Solution of ``A P + P A^T + B B^T = 0`` (the filters are stable)."""
    from scipy.linalg import solve_continuous_lyapunov

    return solve_continuous_lyapunov(A, -B @ B.T)


__all__ = [
    "COMPONENTS",
    "DrydenParameters",
    "DrydenTurbulence",
    "Gusts",
    "POE_ALTITUDES",
    "POE_SIGMA",
    "SEVERITIES",
    "dryden_parameters",
]
