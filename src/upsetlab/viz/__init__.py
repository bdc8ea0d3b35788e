"""upsetlab.viz."""
