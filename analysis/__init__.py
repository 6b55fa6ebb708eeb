"""Analysis over batch results (reports, plots, notebooks), on top of :mod:`cosim` and :mod:`agents`;
:mod:`analysis.plugin` registers the batch report writer through the ``cosim.plugins`` entry point."""
