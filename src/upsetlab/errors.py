"""One exception hierarchy for the whole package.

Every message names the field (or argument), the value that was given and what was expected,
so that a command-line front end can print it as one line.
"""

from __future__ import annotations


class UpsetlabError(Exception):
    """Base class of every error raised on purpose by upsetlab."""


class ModelDefinitionError(UpsetlabError, ValueError):
    """An aircraft specification or model input is malformed or non-physical."""


class SpecFileError(ModelDefinitionError):
    """A specification file cannot be read or parsed (syntax, schema name, encoding)."""


class InputError(UpsetlabError, ValueError):
    """A call or command-line argument is malformed (unknown name, bad value, wrong shape)."""


class ConvergenceError(UpsetlabError, RuntimeError):
    """An iterative computation failed to converge where convergence was required."""


class ReferenceDataError(UpsetlabError, FileNotFoundError):
    """Reference data under ../shared/data (or UPSETLAB_REFDATA) is missing or unreadable."""


class UpsetlabWarning(UserWarning):
    """A result is usable but needs the user's attention.

    Raised through :func:`warnings.warn` when a run or branch leaves a model's identified
    range, a command goes beyond an effector limit, an altitude leaves the atmosphere's
    range, and the like. The computation goes on; the CLI prints each as one
    ``warning: ...`` line on stderr, and results that can carry them list them in a
    ``warnings`` field (and their ``to_dict()``) so JSON output keeps the flag.
    """
