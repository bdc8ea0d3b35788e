"""upsetlab.analysis."""
