"""A real Dask scheduler and worker on loopback, shared by the jobs tests."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from demoshape.tools.dask_local import local_cluster


@pytest.fixture(scope="session")
def scheduler(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    with local_cluster(tmp_path_factory.mktemp("dask")) as address:
        yield address
