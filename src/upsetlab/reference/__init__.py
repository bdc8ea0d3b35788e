"""upsetlab.reference."""
