"""The Optuna studies of ``cosim search`` and ``cosim tune`` (``DIR/study.db``): a folder is resumed only when
its study is the command's own; a corrupt file, another program's SQLite file or another search's study is
refused with one line, before Optuna writes a table into it."""

from __future__ import annotations

import sqlite3
from pathlib import Path

from cosim.scenario import ScenarioError

SQLITE_MAGIC = b"SQLite format 3\x00"


def study_names(db: Path) -> list[str]:
    """The study names an Optuna SQLite file holds (read-only); ScenarioError when it is not such a file."""
    def bad(reason: str) -> ScenarioError:
        return ScenarioError(db, "(file)", f"{reason}; not a study of this command: move it away or choose another --out")

    if db.is_dir():
        raise bad("is a directory")
    try:
        with db.open("rb") as f:
            head = f.read(len(SQLITE_MAGIC))
    except OSError as exc:
        raise bad(f"cannot be read ({exc.strerror})") from None
    if head != SQLITE_MAGIC:
        raise bad("is not an SQLite file (corrupt or truncated)")
    try:
        con = sqlite3.connect(f"file:{db.resolve()}?mode=ro", uri=True)
        try:
            tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
            if not {"studies", "version_info", "trials"} <= tables:
                raise bad("is an SQLite file without Optuna's tables")
            return [str(r[0]) for r in con.execute("SELECT study_name FROM studies")]
        finally:
            con.close()
    except sqlite3.Error as exc:
        raise bad(f"cannot be read as SQLite ({exc})") from None


def check_study_folder(out: Path, db: Path, *, resume: bool, own: str | None) -> None:
    """Refuse, before any work: resuming where there is no study, starting over a study without --resume,
    and resuming a file that is not an Optuna study or whose study is not ``own`` (None: any single study)."""
    if not resume:
        if db.exists():
            raise ScenarioError(out, "--out", f"holds a study already ({db}); pass --resume to continue it")
        return
    if not db.exists():
        raise ScenarioError(out, "--resume", f"no study to resume here (no {db.name}); run without --resume "
                            "to start one")
    names = study_names(db)
    if not names:
        raise ScenarioError(db, "(file)", "holds no study; run without --resume in an empty folder")
    if (own is None and len(names) != 1) or (own is not None and own not in names):
        want = f"the study {own!r}" if own is not None else "one study"
        raise ScenarioError(db, "(file)", f"holds {', '.join(map(repr, names[:5]))}, not {want}: it is not this "
                            "command's study (another scenario, controller or objective); use another --out")
