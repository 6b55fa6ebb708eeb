"""Fault injection for batch drills and tests: make a worker die, hang or raise before a run.

A job's ``fault`` field, or the environment variable ``COSIM_BATCH_FAULT="PATTERN=FAULT[;PATTERN=FAULT...]"``
(PATTERN an fnmatch pattern on the run id, read in the worker), makes the worker do FAULT before the run:
``kill`` (SIGKILL itself), ``segfault`` (a real invalid memory read), ``exit`` (``os._exit(3)``), ``hang``
(sleep forever) or ``raise`` (RuntimeError).
"""

from __future__ import annotations

import fnmatch
import os
import signal
import time

FAULT_ENV = "COSIM_BATCH_FAULT"
FAULTS = ("kill", "segfault", "exit", "hang", "raise")


def fault_for(run_id: str, fault: str | None = None) -> str | None:
    """The fault to inject for a run: ``fault`` when given, else a match in $COSIM_BATCH_FAULT."""
    if fault:
        return fault
    spec = os.environ.get(FAULT_ENV, "")
    for item in filter(None, (s.strip() for s in spec.split(";"))):
        pattern, _, name = item.partition("=")
        if fnmatch.fnmatchcase(run_id, pattern.strip()):
            return name.strip()
    return None


def inject(fault: str) -> None:
    """Do ``fault`` in this process (most of them end it)."""
    if fault == "kill":
        os.kill(os.getpid(), signal.SIGKILL)
    elif fault == "segfault":
        import ctypes

        ctypes.string_at(0)  # a real invalid read: the process dies of SIGSEGV
    elif fault == "exit":
        os._exit(3)
    elif fault == "hang":
        while True:
            time.sleep(3600)
    elif fault == "raise":
        raise RuntimeError("injected fault (fault-injection hook)")
    else:
        raise ValueError(f"unknown fault {fault!r}; known: {', '.join(FAULTS)}")
