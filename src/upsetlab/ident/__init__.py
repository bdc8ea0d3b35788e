"""Aerodynamic model identification by multivariate orthogonal functions (Morelli 1995).

* :func:`mof` - polynomial model structure and parameters from scattered or gridded data
  (``method="classic"``: Morelli 1995 / SIDPAC ``offit.m``; ``"forward"``: greedy orthogonal
  forward selection), returning a :class:`MOFResult`;
* :func:`mof_blended` - polynomials on overlapping subspaces of one input blended with
  normalized Gaussian weights (:class:`~upsetlab.model.aero.blended.BlendedPolynomialComponent`);
* :func:`table_to_data`, :func:`load_data`, :func:`identify_from_csv` - data helpers.
"""

from upsetlab.ident.blended import BlendedMOFResult, mof_blended
from upsetlab.ident.data import load_data, prepare_data, table_to_data
from upsetlab.ident.mof import (
    MOFResult,
    candidate_terms,
    evaluate_terms,
    format_term,
    identify_from_csv,
    mof,
)

__all__ = [
    "BlendedMOFResult",
    "MOFResult",
    "candidate_terms",
    "evaluate_terms",
    "format_term",
    "identify_from_csv",
    "load_data",
    "mof",
    "mof_blended",
    "prepare_data",
    "table_to_data",
]
