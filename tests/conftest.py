"""Shared pytest set-up: the switch that regenerates the scenario suite's golden metrics."""

from __future__ import annotations

import pytest


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--regen-goldens",
        action="store_true",
        default=False,
        help="rewrite tests/golden/*.json from this run instead of comparing (scenario regression suite)",
    )
