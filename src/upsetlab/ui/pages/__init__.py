"""The pages of the web front end (one module per page; see upsetlab.ui.registry)."""
