"""One-parameter continuation methods: natural, nrs, kwatny-chang, arclength."""

from __future__ import annotations

from .arclength import run_arclength
from .kwatny_chang import run_kwatny_chang
from .natural import run_natural
from .nrs import run_nrs

__all__ = ["run_arclength", "run_kwatny_chang", "run_natural", "run_nrs"]
