"""``python -m upsetlab``: the command-line interface."""

from upsetlab.cli import main

main()
