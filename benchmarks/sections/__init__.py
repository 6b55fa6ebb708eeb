"""The sections of :mod:`benchmarks.run_all`, one module each; their shared helpers are in :mod:`benchmarks.common`."""
