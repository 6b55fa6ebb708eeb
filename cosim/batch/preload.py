"""Imported once where workers start from (the supervisor when they fork, the forkserver otherwise): the
run's code and every plugin (the built-in controllers among them), so a worker's first run imports nothing."""

import cosim.runner  # noqa: F401 - imported for its side effect: the run's modules are loaded
from cosim import plugins

plugins.load()
