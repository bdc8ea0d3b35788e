"""upsetlab.model.aero."""
