"""The ``analysis`` plugin of the world (entry point ``cosim.plugins: analysis``): registers the batch
report writer (:func:`analysis.report.write_report`), imported only when a report is written."""

from __future__ import annotations

from pathlib import Path

from cosim import plugins


def _write_report(out_dir: str | Path) -> Path:
    from analysis.report import write_report  # matplotlib: only when a report is written

    return write_report(out_dir)


def register() -> None:
    """Register the report writer of ``cosim batch``, ``cosim report`` and ``cosim tune``."""
    plugins.set_report_writer(_write_report)
