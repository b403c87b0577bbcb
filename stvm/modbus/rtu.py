"""Modbus RTU slave on a serial line (the seed's link: 19200 baud, 8 data bits, even parity,
1 stop bit, slave address 1), over the same PDU layer and scan host as TCP.

No pyserial: the port is opened with ``os.open`` and set up with ``termios`` (POSIX only), and
read from the event loop with ``add_reader``. A frame ends after 3.5 character times of silence
(1.75 ms above 19200 baud, as the spec fixes it). A frame with a bad CRC or for another slave
address is dropped without a reply, as on a shared RS-485 line; address 0 is a broadcast: writes
are applied, nothing is answered.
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


def open_serial(path: str, baud: int = 19200, parity: str = "E", stopbits: int = 1) -> int:
    """Open and configure a serial port (raw, 8 data bits); returns the file descriptor."""
    if baud not in _BAUD:
        raise ValueError(f"unsupported baud rate {baud} (one of {sorted(_BAUD)})")
    parity = parity.upper()
    if parity not in ("N", "E", "O") or stopbits not in (1, 2):
        raise ValueError("parity is N, E or O and stop bits 1 or 2")
    fd = os.open(path, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
    try:
        iflag, oflag, cflag, lflag, _, _, cc = termios.tcgetattr(fd)
        iflag = 0 if parity == "N" else termios.INPCK
        oflag = 0
        lflag = 0
        cflag = termios.CS8 | termios.CREAD | termios.CLOCAL
        if parity != "N":
            cflag |= termios.PARENB | (termios.PARODD if parity == "O" else 0)
        if stopbits == 2:
            cflag |= termios.CSTOPB
        cc[termios.VMIN], cc[termios.VTIME] = 0, 0
        speed = _BAUD[baud]
        try:
            termios.tcsetattr(fd, termios.TCSANOW, [iflag, oflag, cflag, lflag, speed, speed, cc])
        except termios.error as exc:
            raise OSError(f"{path}: cannot set {baud} 8{parity}{stopbits}: {exc}") from None
        got = termios.tcgetattr(fd)
        if parity != "N" and not got[2] & termios.PARENB:
            raise OSError(f"{path} does not support parity {parity} (a pty cannot; use N)")
    except BaseException:
        os.close(fd)
        raise
    return fd


class RtuServer:
    """Serves the register map on one serial line as slave ``unit``."""

    def __init__(self, host: ScanHost, rmap: RegisterMap | None = None, *, unit: int = 1,
                 baud: int = 19200) -> None:
        if not 1 <= unit <= 247:
            raise ValueError("an RTU slave address is 1..247")
        self.host = host
        self.rmap = rmap or RegisterMap.for_profile(host.memory.profile)
        self.unit = unit
        self.silence = 1.75e-3 if baud > 19200 else 3.5 * 11 / baud
        self.fd: int | None = None
        self._buf = bytearray()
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
        self._buf += data
        if self._timer is not None:
            self._timer.cancel()
        self._timer = asyncio.get_running_loop().call_later(self.silence, self._frame_end)

    def _frame_end(self) -> None:
        self._timer = None
        frame, self._buf = bytes(self._buf), bytearray()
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
