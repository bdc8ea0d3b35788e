"""upsetlab.ident."""
