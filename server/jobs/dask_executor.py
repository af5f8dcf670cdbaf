"""Learning runs on a Dask distributed cluster: each block of runs is one independent task.

The learning code is the domain's :func:`demoshape.core.experiment.run_block`, the same as the local executor runs;
run ``i`` gives the same numbers wherever it is computed, so a study through Dask equals the local one.
Workers need demoshape installed (the same version); nothing else is shipped to them but the blocks.
"""

from __future__ import annotations

from distributed import Client, as_completed

from demoshape.core.experiment import BlockResult, Progress, RunBlock, run_block


def _compute(block: RunBlock) -> BlockResult:
    return run_block(block)


class DaskExecutor:
    """Callable as a :data:`demoshape.core.study.Executor`; ``address`` is the scheduler, e.g. ``tcp://host:8786``."""

    def __init__(self, address: str, timeout: float = 30.0) -> None:
        self.client = Client(address, timeout=timeout, set_as_default=False)

    def __call__(self, todo: list[RunBlock], progress: Progress) -> list[BlockResult]:
        total = sum(b.count * b.settings.episodes for b in todo)
        futures = self.client.map(_compute, todo, pure=False)
        out: list[BlockResult] = []
        done = 0
        try:
            with self.client.as_current():
                for future in as_completed(futures):
                    result = future.result()
                    out.append(result)
                    done += len(result.greedy) * result.returns.shape[1]
                    progress(done, total)
        except BaseException:
            self.client.cancel(futures)
            raise
        return out

    def close(self) -> None:
        self.client.close()
