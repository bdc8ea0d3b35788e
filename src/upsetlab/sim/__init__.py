"""upsetlab.sim."""
