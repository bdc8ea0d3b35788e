"""upsetlab.bifurcation."""
