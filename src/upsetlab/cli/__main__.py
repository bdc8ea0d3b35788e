"""``python -m upsetlab.cli``: the command-line interface (the same as the ``upsetlab`` command)."""

from upsetlab.cli import main

main()
