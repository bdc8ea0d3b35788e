"""Example upsetlab plug-in: the ``sigmoid`` component kind and ``upsetlab example-kinds``."""
