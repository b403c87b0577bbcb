"""A small, exact Modbus TCP server over the scan host, with MBAP framing of its own.

Why not pymodbus's server: 3.16.1 answers only the first of several requests pipelined in one
TCP segment (DESIGN.md §10, reference/twido.md §6), routes an over-limit quantity to exception
01 instead of 03, answers an unknown unit with 04, and calls its datastore hook twice for FC6.
The framing is 30 lines; owning it makes each of those behaviours exact and testable. pymodbus
remains the client in the tests and the reference server in the benchmark.

Per connection (an ``asyncio.Protocol``): bytes accumulate in a buffer; every complete frame is
queued and answered in order. Reads are answered at once from the host's latest snapshot; a
write is handed to the host and the queue waits for its completion before the next request, so
replies keep the order of the requests. A frame whose MBAP header is malformed (protocol id not
0, length outside 2..254) closes that connection; so does a frame left incomplete for
``frame_timeout`` seconds. Other connections are never affected, and no exception escapes.
"""

from __future__ import annotations

import asyncio
import contextlib
import logging
import threading
from collections import deque
from collections.abc import Iterable
from concurrent.futures import Future

from stvm.modbus import pdu as P
from stvm.modbus.host import ScanHost
from stvm.modbus.register_map import RegisterMap

log = logging.getLogger("stvm.modbus")

MAX_QUEUED = 256  # frames queued on one connection before it stops reading (back-pressure)


class _Connection(asyncio.Protocol):
    def __init__(self, server: ModbusServer) -> None:
        self.server = server
        self.buf = bytearray()
        self.queue: deque[tuple[bytes, int, bytes]] = deque()  # (header, unit, pdu)
        self.waiting = False  # a write of this connection is being applied by the host
        self.transport: asyncio.Transport | None = None
        self.timer: asyncio.TimerHandle | None = None
        self.paused = False
        self.doomed = False  # a malformed frame arrived: answer what came before, then close

    # --- asyncio callbacks -----------------------------------------------------------------
    def connection_made(self, transport: asyncio.BaseTransport) -> None:
        assert isinstance(transport, asyncio.Transport)
        self.transport = transport
        self.server._connections.add(self)

    def connection_lost(self, exc: Exception | None) -> None:
        self.server._connections.discard(self)
        self._cancel_timer()
        self.transport = None

    def data_received(self, data: bytes) -> None:
        if self.doomed:
            return
        try:
            self.buf += data
            self._frame()
            self._run()
        except Exception:  # noqa: BLE001 - the server never dies; this client is dropped
            log.exception("modbus: closing a connection after an internal error")
            self._close()

    # --- framing ---------------------------------------------------------------------------
    def _frame(self) -> None:
        buf = self.buf
        pos = 0
        n = len(buf)
        while n - pos >= 7:
            length = (buf[pos + 4] << 8) | buf[pos + 5]
            if buf[pos + 2] or buf[pos + 3] or not 2 <= length <= 254:
                # protocol id must be 0 (Modbus) and the length fit one ADU: no resync possible
                self.doomed = True
                buf.clear()
                self._cancel_timer()
                return
            end = pos + 6 + length
            if end > n:
                break
            self.queue.append((bytes(buf[pos:pos + 4]), buf[pos + 6], bytes(buf[pos + 7:end])))
            pos = end
        if pos:
            del buf[:pos]
        self._cancel_timer()
        if buf and self.transport is not None:
            loop = asyncio.get_running_loop()
            self.timer = loop.call_later(self.server.frame_timeout, self._close)
        if len(self.queue) > MAX_QUEUED and self.transport is not None and not self.paused:
            self.transport.pause_reading()
            self.paused = True

    def _cancel_timer(self) -> None:
        if self.timer is not None:
            self.timer.cancel()
            self.timer = None

    def _close(self) -> None:
        self.queue.clear()
        if self.transport is not None:
            self.transport.close()

    # --- answering -------------------------------------------------------------------------
    def _run(self) -> None:
        out: list[bytes] = []
        server = self.server
        while self.queue and not self.waiting:
            header, unit, request = self.queue.popleft()
            if server.unit_ids is not None and unit not in server.unit_ids:
                reply: bytes | P.WriteRequest = P.exception(request[0] if request else 0,
                                                            P.GATEWAY_TARGET_FAILED)
            else:
                reply = P.handle(request, server.rmap, server.host.snapshot)
            if isinstance(reply, P.WriteRequest):
                fut = server.host.submit(reply.writes)
                if fut.done():  # applied at once (no scan was running)
                    ok = fut.exception() is None
                    out.append(_adu(header, unit, reply.reply if ok else P.exception(
                        request[0], P.SERVER_DEVICE_FAILURE)))
                    continue
                self.waiting = True
                loop = asyncio.get_running_loop()
                pending = (header, unit, reply.reply, request[0])
                fut.add_done_callback(
                    lambda f, p=pending, lp=loop: lp.call_soon_threadsafe(self._written, f, p))
                break
            out.append(_adu(header, unit, reply))
        if out and self.transport is not None:
            self.transport.write(b"".join(out) if len(out) > 1 else out[0])
        if self.doomed and not self.queue and not self.waiting:
            self._close()
            return
        if self.paused and len(self.queue) <= MAX_QUEUED // 2 and self.transport is not None:
            self.transport.resume_reading()
            self.paused = False

    def _written(self, fut: Future[None], pending: tuple[bytes, int, bytes, int]) -> None:
        header, unit, reply, fc = pending
        self.waiting = False
        if fut.exception() is not None:  # validated before, so this is a server-side failure
            reply = P.exception(fc, P.SERVER_DEVICE_FAILURE)
        if self.transport is not None:
            self.transport.write(_adu(header, unit, reply))
        try:
            self._run()
        except Exception:  # noqa: BLE001
            log.exception("modbus: closing a connection after an internal error")
            self._close()


def _adu(header: bytes, unit: int, reply: bytes) -> bytes:
    n = len(reply) + 1
    return header + bytes((n >> 8, n & 0xFF, unit)) + reply


class ModbusServer:
    """Modbus TCP over a :class:`ScanHost`. ``unit_ids=None`` answers every unit id; a set
    restricts it (other ids get exception 0x0B, gateway target failed to respond)."""

    def __init__(self, host: ScanHost, rmap: RegisterMap | None = None, *,
                 unit_ids: Iterable[int] | None = None, frame_timeout: float = 3.0) -> None:
        self.host = host
        self.rmap = rmap or RegisterMap.for_profile(host.memory.profile)
        self.unit_ids = None if unit_ids is None else frozenset(unit_ids)
        self.frame_timeout = frame_timeout
        self._connections: set[_Connection] = set()
        self._servers: list[asyncio.AbstractServer] = []

    async def start_tcp(self, host: str = "127.0.0.1", port: int = 5020) -> tuple[str, int]:
        """Listen; returns the bound (host, port) (port 0 picks a free one)."""
        loop = asyncio.get_running_loop()
        srv = await loop.create_server(lambda: _Connection(self), host, port, reuse_address=True)
        self._servers.append(srv)
        sockname = srv.sockets[0].getsockname()
        return sockname[0], sockname[1]

    async def close(self) -> None:
        for srv in self._servers:
            srv.close()
        for conn in list(self._connections):
            conn._close()
        for srv in self._servers:
            with contextlib.suppress(Exception):
                await srv.wait_closed()
        self._servers.clear()


class ServerThread:
    """Runs a :class:`ModbusServer` on its own event loop in a background thread
    (for ``stvm serve``, tests and scripts). ``address`` is the bound (host, port)."""

    def __init__(self, server: ModbusServer, host: str = "127.0.0.1", port: int = 0) -> None:
        self.server = server
        self._host, self._port = host, port
        self.loop = asyncio.new_event_loop()
        self.address: tuple[str, int] = ("", 0)
        self._thread = threading.Thread(target=self._main, name="stvm-modbus", daemon=True)
        self._ready = threading.Event()
        self._error: BaseException | None = None

    def _main(self) -> None:
        asyncio.set_event_loop(self.loop)
        try:
            self.address = self.loop.run_until_complete(
                self.server.start_tcp(self._host, self._port))
        except BaseException as exc:  # noqa: BLE001 - reported by start()
            self._error = exc
            self._ready.set()
            return
        self._ready.set()
        self.loop.run_forever()
        self.loop.run_until_complete(self.server.close())
        self.loop.close()

    def start(self) -> tuple[str, int]:
        self._thread.start()
        self._ready.wait(10)
        if self._error is not None:
            raise self._error
        return self.address

    def stop(self) -> None:
        if self._thread.is_alive():
            self.loop.call_soon_threadsafe(self.loop.stop)
            self._thread.join(10)

    def __enter__(self) -> ServerThread:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()
