"""The latency benchmark's parts, for behaviour (not speed): the delay proxy really delays each direction and
keeps order under jitter, and one tiny run of ``demoshape bench latency`` reports every row it was asked for."""

from __future__ import annotations

import asyncio
import json
import socket
import threading
import time
from collections.abc import Iterator

import httpx
import pytest

from demoshape.tools.delay_proxy import Delay, DelayProxy, round_trip_ms
from demoshape.tools.latency_bench import Plan, run_latency_bench
from demoshape.tools.latency_figures import Condition, table
from tests.support.live import LiveServer


@pytest.fixture(scope="module")
def live(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    server = LiveServer(tmp_path_factory.mktemp("latency")).start()
    yield server
    server.stop()


def test_a_round_trip_through_the_proxy_takes_at_least_twice_the_delay(live: LiveServer) -> None:
    with DelayProxy(live.port, Delay(40)) as proxy, httpx.Client(timeout=10) as client:
        rtt = round_trip_ms(f"{proxy.url}/api/health", lambda u: client.get(u).raise_for_status())
        assert client.get(f"{proxy.url}/api/health").json()["status"] == "ok"
    assert rtt >= 80.0


def _echo_server() -> tuple[socket.socket, int]:
    srv = socket.create_server(("127.0.0.1", 0))

    def serve() -> None:
        conn, _ = srv.accept()
        with conn:
            while chunk := conn.recv(65536):
                conn.sendall(chunk)

    threading.Thread(target=serve, daemon=True).start()
    return srv, srv.getsockname()[1]


def test_jitter_delays_every_chunk_and_keeps_their_order() -> None:
    srv, port = _echo_server()
    sent: dict[int, float] = {}
    got: list[tuple[int, float]] = []

    async def talk(proxy_port: int) -> None:
        reader, writer = await asyncio.open_connection("127.0.0.1", proxy_port)
        buf = b""
        for i in range(60):
            sent[i] = time.perf_counter()
            writer.write(f"{i:04d}".encode())
            await writer.drain()
            await asyncio.sleep(0.002)
        while len(got) < 60:
            buf += await asyncio.wait_for(reader.read(4096), 10)
            while len(buf) >= 4:
                got.append((int(buf[:4]), time.perf_counter()))
                buf = buf[4:]
        writer.close()

    with srv, DelayProxy(port, Delay(30, 20), seed=3) as proxy:
        asyncio.run(talk(proxy.port))
    assert [i for i, _ in got] == list(range(60))
    assert min((at - sent[i]) * 1000 for i, at in got) >= 2 * (30 - 20)


def test_a_tiny_run_reports_every_row(capsys: pytest.CaptureFixture[str]) -> None:
    plan = Plan((Delay(30),), games=1, tubes=1, min_play_s=0, timeout_s=90)
    code = run_latency_bench(plan, as_json=True)
    figures = json.loads(capsys.readouterr().out)
    assert code == 0, figures
    (row,) = figures["conditions"]
    assert row["label"] == "30 ms" and row["finished"] and row["errors"] == []
    assert row["rtt_ms"] >= 60.0
    assert row["games"] == 1 and row["frames_compared"] > 0 and row["episodes_complete"] >= 1
    assert row["latency_samples"] >= 1 and row["latency_p50_ms"] > 0


def test_the_table_has_a_row_per_condition_with_ratios_against_d0() -> None:
    rows = [Condition("0 ms", 0, 0, latencies_ms=[50.0, 60.0], complete=4, successes=4),
            Condition("100 ms", 100, 0, latencies_ms=[250.0, 260.0], complete=4, successes=2, mispredictions=3,
                      flaps=300),
            Condition("100 ms +-10", 100, 10)]  # fmt: skip
    lines = table(rows).splitlines()
    assert len(lines) == 2 + 3
    assert "| 100 ms | n/a | 255 / 260 (4.64x / 4.36x) | 2 | 50 % of 4 (0.50x) | 10.0 |" in lines[3]
    assert lines[4].startswith("| 100 ms +-10 |") and "n/a / n/a" in lines[4]
