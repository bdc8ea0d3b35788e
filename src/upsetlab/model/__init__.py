"""upsetlab.model."""
