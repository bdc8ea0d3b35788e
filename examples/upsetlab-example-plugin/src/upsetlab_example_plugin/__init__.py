"""Example upsetlab plug-in: the ``sigmoid`` component kind, ``upsetlab example-kinds``, the
continuation method ``fixed-step`` and the UI page ``example-kinds``."""
