"""Shared pytest set-up: the switch that regenerates the scenario suite's golden metrics, and the Ray driver."""

from __future__ import annotations

import importlib.util
import multiprocessing
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

import pandas as pd
import pytest

from cosim.batch import Job


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--regen-goldens",
        action="store_true",
        default=False,
        help="rewrite tests/golden/*.json from this run instead of comparing (scenario regression suite)",
    )


RayBatch = Callable[..., pd.DataFrame]


def _drive_ray_batch(conn: Connection, jobs: Sequence[Job], out: Path, kwargs: dict[str, Any]) -> None:
    from cosim.batch import run_batch

    try:
        conn.send(run_batch(jobs, out, backend="ray", progress=False, **kwargs))
    except BaseException as exc:  # noqa: BLE001 - reported to the test, which fails with it
        conn.send(exc)
    finally:
        conn.close()


@pytest.fixture
def ray_batch() -> RayBatch:
    """``run_batch(jobs, out, backend="ray", **kwargs)`` in a fresh interpreter, as ``cosim batch --backend ray``
    runs it: one Ray session per process.

    Ray does not support a second ``ray.init`` after ``ray.shutdown`` in one process (ray-project/ray#31145):
    its core worker's threads (gRPC, GCS client, io) outlive the shutdown. In the test process every Ray test
    left one set of them behind, and the process could crash at exit after the last test had passed (exit
    139 in CI). The driver's exit status is checked here, so a crash of Ray at exit fails the test that
    caused it. Calling it skips the rest of the test when Ray is not installed (found without importing it).
    """

    def run(jobs: Sequence[Job], out: Path, **kwargs: Any) -> pd.DataFrame:
        if importlib.util.find_spec("ray") is None:
            pytest.skip("the Ray backend needs the 'ray' package")
        ctx = multiprocessing.get_context("spawn")
        recv, send = ctx.Pipe(duplex=False)
        proc = ctx.Process(target=_drive_ray_batch, args=(send, list(jobs), Path(out), kwargs))
        proc.start()
        send.close()
        try:
            result = recv.recv()
        except EOFError:
            result = None
        proc.join()
        if isinstance(result, BaseException):
            raise result
        assert proc.exitcode == 0, f"the Ray driver process exited with {proc.exitcode}"
        assert isinstance(result, pd.DataFrame), "the Ray driver process sent no summary"
        return result

    return run
