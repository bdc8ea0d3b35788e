"""Job functions for the pages: plain functions ``fn(progress, *args)`` run by
:class:`upsetlab.ui.jobs.JobRunner` in child processes. These modules never import NiceGUI."""
