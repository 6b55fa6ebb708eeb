"""An exclusive lock on a batch's output folder, so two batches never write the same runs at once.

``out/.cosim.lock`` is held with ``fcntl.flock`` for the batch's lifetime and names its holder (pid, host,
start time). The kernel drops a flock when its process dies, so a lock left by a killed batch is simply
taken over; the file's text then names the dead holder and is rewritten.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import socket
import time
from collections.abc import Iterator
from pathlib import Path

from cosim.runner import OutputError

LOCK_NAME = ".cosim.lock"


class FolderLocked(OutputError):
    """Another batch holds the output folder."""


def _holder(text: str) -> str:
    try:
        h = json.loads(text)
        return f"pid {h['pid']} on {h['host']}, started {h['started']}"
    except (ValueError, KeyError, TypeError):
        return "an unknown process"


@contextlib.contextmanager
def locked_folder(out: Path) -> Iterator[Path]:
    """Hold ``out``'s lock for the ``with`` block, or raise :class:`FolderLocked` naming the holder."""
    path = Path(out) / LOCK_NAME
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as exc:
        raise OutputError(f"{out}: cannot create the lock file {path}: {exc.strerror or exc}") from None
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            with open(path) as f:
                holder = _holder(f.read())
            raise FolderLocked(f"{out}: another batch is writing here ({holder}); wait for it, or choose "
                               "another --out") from None
        info = {"pid": os.getpid(), "host": socket.gethostname(),
                "started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
        with contextlib.suppress(OSError):  # a full disk: the lock holds, only its label is missing
            os.ftruncate(fd, 0)
            os.pwrite(fd, json.dumps(info).encode(), 0)
        try:
            yield path
        finally:
            with contextlib.suppress(OSError):
                os.ftruncate(fd, 0)
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)
