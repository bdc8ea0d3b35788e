"""Reference-data loaders: published aircraft data turned into validated specifications.

The data live outside the package, in ``../shared/data`` next to the repository (or in the
folder named by ``$UPSETLAB_REFDATA``); see ``docs/reference_data.md``.

* :func:`f16_stevens_lewis` - Stevens & Lewis F-16 tables (``f16_tables``);
* :func:`gtm_designsim` - NASA GTM T2 of GTM_DesignSim (``gtm_tables``);
* :func:`nesc_sphere`, :func:`nesc_brick` - vehicles of NESC check cases 1-3;
* :func:`nesc_case`, :func:`nesc_initial_state` - their reference trajectories;
* :func:`refdata_dir`, :func:`refdata_available`, :func:`require_refdata` - where the data are,
  and the skip-or-fail helper of the tests (``UPSETLAB_REQUIRE_REFDATA=1`` makes it fail).
"""

from upsetlab.reference._paths import (
    refdata_available,
    refdata_dir,
    refdata_file,
    require_refdata,
)
from upsetlab.reference.f16 import F16_TYPOS, F16Tables, f16_stevens_lewis, f16_tables
from upsetlab.reference.gtm import (
    GTMTables,
    gtm_designsim,
    gtm_max_total_thrust,
    gtm_parameters,
    gtm_raw,
    gtm_tables,
)
from upsetlab.reference.nesc import (
    body_from_ned,
    dml_constants,
    nesc_brick,
    nesc_case,
    nesc_case_path,
    nesc_initial_state,
    nesc_sphere,
)

__all__ = [
    "F16_TYPOS",
    "F16Tables",
    "GTMTables",
    "body_from_ned",
    "dml_constants",
    "f16_stevens_lewis",
    "f16_tables",
    "gtm_designsim",
    "gtm_max_total_thrust",
    "gtm_parameters",
    "gtm_raw",
    "gtm_tables",
    "nesc_brick",
    "nesc_case",
    "nesc_case_path",
    "nesc_initial_state",
    "nesc_sphere",
    "refdata_available",
    "refdata_dir",
    "refdata_file",
    "require_refdata",
]
