"""upsetlab.continuation."""
