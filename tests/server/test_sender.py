"""The sender thread's batch of ``send(2)`` calls against real sockets: whole frames in order, and a socket whose
buffer is full gets the rest of its bytes through the event loop, still in order (``server/play/sender.py``)."""

from __future__ import annotations

import asyncio
import socket

from demoshape.server.play.sender import ChannelTransport


class _Sink(asyncio.Protocol):
    def __init__(self) -> None:
        self.got = bytearray()

    def data_received(self, data: bytes) -> None:
        self.got += data


async def _pair(small: bool) -> tuple[ChannelTransport, socket.socket]:
    """A server-side transport (through a channel) and the raw client socket at its other end."""
    loop = asyncio.get_running_loop()
    accepted: asyncio.Future[asyncio.Transport] = loop.create_future()

    def factory() -> asyncio.Protocol:
        class P(asyncio.Protocol):
            def connection_made(self, transport: asyncio.BaseTransport) -> None:
                assert isinstance(transport, asyncio.Transport)
                accepted.set_result(transport)

        return P()

    server = await loop.create_server(factory, "127.0.0.1", 0)
    port = server.sockets[0].getsockname()[1]
    client = socket.socket()
    if small:
        client.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
    client.connect(("127.0.0.1", port))
    transport = await accepted
    if small:
        transport.get_extra_info("socket").setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, 4096)
    server.close()
    return ChannelTransport(transport, loop), client


def _read_all(sock: socket.socket, n: int) -> bytes:
    sock.settimeout(10)
    out = bytearray()
    while len(out) < n:
        chunk = sock.recv(1 << 16)
        assert chunk, "the connection closed early"
        out += chunk
    return bytes(out)


def test_frames_of_many_sockets_arrive_whole_and_in_order() -> None:
    async def run() -> None:
        pairs = [await _pair(False) for _ in range(20)]
        for k in range(50):  # 50 rounds of one frame per socket, as the ticker writes them
            for i, (ch, _) in enumerate(pairs):
                ch.write(f"{i}:{k};".encode())
            await asyncio.sleep(0)
        for i, (ch, sock) in enumerate(pairs):
            want = "".join(f"{i}:{k};" for k in range(50)).encode()
            assert await asyncio.to_thread(_read_all, sock, len(want)) == want
            ch.close()
            sock.close()

    asyncio.run(run())


def test_a_socket_that_falls_behind_gets_the_rest_in_order_through_the_loop() -> None:
    async def run() -> None:
        ch, sock = await _pair(True)
        chunk = bytes(range(256)) * 64  # 16 KiB: a few fill the tiny buffers, the rest goes through the loop
        want = b"".join(bytes([k]) + chunk for k in range(40))
        for k in range(40):
            ch.write(bytes([k]) + chunk)
            if k % 3 == 0:
                await asyncio.sleep(0)
        reader = asyncio.create_task(asyncio.to_thread(_read_all, sock, len(want)))
        while not reader.done():  # the loop must keep running: it writes what the kernel did not take
            await asyncio.sleep(0.01)
        assert reader.result() == want
        from demoshape.server.play.sender import sender

        assert sender().short_writes > 0
        ch.close()
        sock.close()

    asyncio.run(run())
