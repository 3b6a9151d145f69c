"""Shared fixtures: the seed-paper parameters and one Green-matrix cache per test session."""

from __future__ import annotations

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import pytest

from wheelrail.green import GreenCache
from wheelrail.io import load_parameters
from wheelrail.model import Parameters


@pytest.fixture(scope="session")
def params() -> Parameters:
    """The seed paper's track, wheel and contact (preset ``seed-paper``)."""
    return load_parameters()


@pytest.fixture(scope="session")
def green_cache(tmp_path_factory: pytest.TempPathFactory) -> GreenCache:
    """A Green-matrix cache shared by the tests of one session (never the user's cache)."""
    return GreenCache(tmp_path_factory.mktemp("green-cache"))
