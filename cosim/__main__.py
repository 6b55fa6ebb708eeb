"""``python -m cosim``: the same command line as ``cosim``."""

import sys

from cosim.cli import main

if __name__ == "__main__":  # not in the batch's spawned workers, which import this module as __mp_main__
    sys.exit(main())
