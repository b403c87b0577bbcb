"""Modbus RTU slave on a serial line (the seed's link: 19200 baud, 8 data bits, even parity,
1 stop bit, slave address 1), over the same PDU layer and scan host as TCP.

No pyserial: the port is opened with ``os.open`` and set up with ``termios`` (POSIX only), and
read from the event loop with ``add_reader``. A frame ends after 3.5 character times of silence
(1.75 ms above 19200 baud, as the spec fixes it). A frame with a bad CRC or for another slave
address is dropped without a reply, as on a shared RS-485 line; address 0 is a broadcast: writes
are applied, nothing is answered.

Optionally (``check_gap``, ``stvm serve --rtu-check-gap``) a frame with a silence longer than
1.5 character times between two of its characters is dropped, as the spec wants. It is off by
default: the gap is measured between the reads of the event loop, and a USB serial adapter
delivers bytes in packets (1..16 ms latency timers) and a loaded host wakes late, so a sound
frame can look gapped (a frame torn by more than 3.5 characters is split, and both parts fail
their CRC, check or not).
"""

from __future__ import annotations

import asyncio
import logging
import os
import termios
from concurrent.futures import Future

from stvm.modbus import pdu as P
from stvm.modbus.host import ScanHost
from stvm.modbus.register_map import RegisterMap

log = logging.getLogger("stvm.modbus.rtu")

_BAUD = {1200: termios.B1200, 2400: termios.B2400, 4800: termios.B4800, 9600: termios.B9600,
         19200: termios.B19200, 38400: termios.B38400, 57600: termios.B57600,
         115200: termios.B115200}


def crc16(data: bytes) -> int:
    """Modbus CRC-16 (polynomial 0xA001 reflected, initial 0xFFFF); sent low byte first."""
    crc = 0xFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0xA001 if crc & 1 else crc >> 1
    return crc


def with_crc(frame: bytes) -> bytes:
    return frame + crc16(frame).to_bytes(2, "little")


def line_attributes(attrs: list, baud: int = 19200, parity: str = "E",
                    stopbits: int = 1) -> list:
    """The termios attributes for a raw Modbus RTU line, from ``attrs`` (``tcgetattr``'s list):
    8 data bits, parity N/E/O (input parity check on), 1 or 2 stop bits, receiver on, modem
    lines ignored, no echo, no canonical mode, no output processing, reads never block
    (VMIN 0, VTIME 0)."""
    if baud not in _BAUD:
        raise ValueError(f"unsupported baud rate {baud} (one of {sorted(_BAUD)})")
    parity = parity.upper()
    if parity not in ("N", "E", "O") or stopbits not in (1, 2):
        raise ValueError("parity is N, E or O and stop bits 1 or 2")
    cc = list(attrs[6])
    iflag = 0 if parity == "N" else termios.INPCK
    cflag = termios.CS8 | termios.CREAD | termios.CLOCAL
    if parity != "N":
        cflag |= termios.PARENB | (termios.PARODD if parity == "O" else 0)
    if stopbits == 2:
        cflag |= termios.CSTOPB
    cc[termios.VMIN], cc[termios.VTIME] = 0, 0
    speed = _BAUD[baud]
    return [iflag, 0, cflag, 0, speed, speed, cc]


def open_serial(path: str, baud: int = 19200, parity: str = "E", stopbits: int = 1) -> int:
    """Open and configure a serial port (:func:`line_attributes`); returns the file descriptor.
    Raises OSError when the port does not keep the parity (a Linux pty silently drops it)."""
    line_attributes([0, 0, 0, 0, 0, 0, [0] * 32], baud, parity, stopbits)  # validate first
    parity = parity.upper()
    fd = os.open(path, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
    try:
        want = line_attributes(termios.tcgetattr(fd), baud, parity, stopbits)
        try:
            termios.tcsetattr(fd, termios.TCSANOW, want)
        except termios.error as exc:
            raise OSError(f"{path}: cannot set {baud} 8{parity}{stopbits}: {exc}") from None
        got = termios.tcgetattr(fd)
        if parity != "N" and (got[2] & (termios.PARENB | termios.PARODD)) != (
                want[2] & (termios.PARENB | termios.PARODD)):
            raise OSError(f"{path} does not support parity {parity} (a pty cannot; use N)")
    except BaseException:
        os.close(fd)
        raise
    return fd


class RtuServer:
    """Serves the register map on one serial line as slave ``unit``."""

    def __init__(self, host: ScanHost, rmap: RegisterMap | None = None, *, unit: int = 1,
                 baud: int = 19200, check_gap: bool = False) -> None:
        if not 1 <= unit <= 247:
            raise ValueError("an RTU slave address is 1..247")
        self.host = host
        self.rmap = rmap or RegisterMap.for_profile(host.memory.profile)
        self.unit = unit
        self.silence = 1.75e-3 if baud > 19200 else 3.5 * 11 / baud
        #: t1.5: the longest gap allowed between two characters of one frame (spec §2.5.1.1)
        self.gap = 0.75e-3 if baud > 19200 else 1.5 * 11 / baud
        self.check_gap = check_gap
        self.broken = 0  # frames dropped for a gap longer than t1.5 (check_gap only)
        self.fd: int | None = None
        self._buf = bytearray()
        self._last = 0.0  # when the last bytes arrived (event-loop clock)
        self._gapped = False
        self._timer: asyncio.TimerHandle | None = None
        self._busy = False  # a write is being applied: frames wait (a master waits anyway)
        self.dropped = 0  # frames dropped for a bad CRC or length

    def start(self, path: str, parity: str = "E", stopbits: int = 1, baud: int = 19200) -> None:
        """Open the port and start reading (call on the running event loop)."""
        self.fd = open_serial(path, baud, parity, stopbits)
        asyncio.get_running_loop().add_reader(self.fd, self._readable)

    def close(self) -> None:
        if self.fd is not None:
            try:
                asyncio.get_running_loop().remove_reader(self.fd)
            except RuntimeError:
                pass
            os.close(self.fd)
            self.fd = None

    def _readable(self) -> None:
        try:
            data = os.read(self.fd, 512) if self.fd is not None else b""
        except BlockingIOError:
            return
        except OSError:
            return  # e.g. the other end of a pty went away; keep the server up
        if not data:
            return
        loop = asyncio.get_running_loop()
        self.feed(data, loop.time())
        if self._timer is not None:
            self._timer.cancel()
        self._timer = loop.call_later(self.silence, self._frame_end)

    def feed(self, data: bytes, now: float) -> None:
        """Bytes read at time ``now`` (s). With ``check_gap``, a silence longer than t1.5 but
        shorter than t3.5 inside a frame marks it incomplete: it is dropped at its end."""
        if self.check_gap and self._buf and now - self._last > self.gap:
            self._gapped = True
        self._buf += data
        self._last = now

    def _frame_end(self) -> None:
        self._timer = None
        frame, self._buf = bytes(self._buf), bytearray()
        if self._gapped:
            self._gapped = False
            self.broken += 1
            return
        try:
            self._handle(frame)
        except Exception:  # noqa: BLE001 - the server never dies on a frame
            log.exception("rtu: dropping a frame after an internal error")

    def _handle(self, frame: bytes) -> None:
        if len(frame) < 4 or crc16(frame[:-2]) != int.from_bytes(frame[-2:], "little"):
            self.dropped += 1
            return
        addr, request = frame[0], frame[1:-2]
        if addr not in (0, self.unit) or self._busy:
            return
        reply = P.handle(request, self.rmap, self.host.snapshot)
        if isinstance(reply, P.WriteRequest):
            fut = self.host.submit(reply.writes)
            if fut.done():
                self._send(addr, self._echo(fut, reply, request))
            else:
                self._busy = True
                loop = asyncio.get_running_loop()
                fut.add_done_callback(lambda f, r=reply, q=request, a=addr, lp=loop:
                                      lp.call_soon_threadsafe(self._written, f, r, q, a))
            return
        self._send(addr, reply)

    def _written(self, fut: Future[None], reply: P.WriteRequest, request: bytes, addr: int) -> None:
        self._busy = False
        self._send(addr, self._echo(fut, reply, request))

    @staticmethod
    def _echo(fut: Future[None], reply: P.WriteRequest, request: bytes) -> bytes:
        return reply.reply if fut.exception() is None else P.exception(
            request[0], P.SERVER_DEVICE_FAILURE)

    def _send(self, addr: int, pdu: bytes) -> None:
        if addr == 0 or self.fd is None:  # broadcast: never answered
            return
        try:
            os.write(self.fd, with_crc(bytes((addr,)) + pdu))
        except OSError as exc:
            log.warning("rtu: cannot write a reply: %s", exc)
