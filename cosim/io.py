"""File helpers every writer of the project shares: one atomic write, one file digest.

An atomic write fills a temporary file ``.NAME.XXXX.tmp`` in the target's folder, flushes it to disk
(``fsync``) and renames it over the target, so a reader sees the old file or the new one, never half of one.
The temporary file is removed on every error path, a KeyboardInterrupt included.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

FILE_MODE = 0o644
"""Mode of written files (mkstemp's 0600 would hide a shared result or a shipped policy from other users)."""


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str], *, mode: int = FILE_MODE) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on a clean exit it is synced and renamed to ``path``.

    ``path`` must be a regular file or missing: a folder or a device is refused (OSError) before anything
    is written.
    For writers that want a file name (``DataFrame.to_parquet``, netconvert's ``-o``). The folder is made
    when missing. On any exception the temporary file is removed and the target is left as it was.
    """
    target = Path(path)
    _refuse_special(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    os.close(fd)
    tmp = Path(name)
    try:
        os.chmod(tmp, mode)
        yield tmp
        with open(tmp, "rb+") as fh:
            os.fsync(fh.fileno())
        os.replace(tmp, target)
    finally:
        tmp.unlink(missing_ok=True)


def _refuse_special(target: Path) -> None:
    """An atomic write replaces a regular file only: never a folder, a device (``/dev/full``), a pipe."""
    import errno
    import stat

    try:
        mode = os.stat(target).st_mode
    except OSError:
        return  # missing (or unreadable: the write itself then says why)
    if stat.S_ISDIR(mode):
        raise IsADirectoryError(errno.EISDIR, "is a directory", str(target))
    if not stat.S_ISREG(mode):
        raise OSError(errno.EINVAL, "is not a regular file (a device, pipe or socket)", str(target))


def write_atomic(path: str | os.PathLike[str], data: bytes | str, *, mode: int = FILE_MODE) -> Path:
    """Write ``data`` (str as UTF-8) to ``path`` atomically; returns the path."""
    raw = data.encode("utf-8") if isinstance(data, str) else data
    with atomic_path(path, mode=mode) as tmp:
        tmp.write_bytes(raw)
    return Path(path)


def sha256_file(path: str | os.PathLike[str]) -> str:
    """Hex SHA-256 of a file's bytes (read in 1 MiB blocks)."""
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


__all__ = ["FILE_MODE", "atomic_path", "sha256_file", "write_atomic"]
