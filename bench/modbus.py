"""Benchmark: stvm's Modbus slave (PLC scanning) next to a bare pymodbus 3.16.1 server.

Each server runs in a process of its own on a loopback ephemeral port; the load comes from this
process: ``--clients`` asyncio connections, each sending one request and waiting for its reply
(no pipelining, so latency is the full round trip), for ``--seconds`` per workload. Workloads:
FC3 read of 10 registers, FC16 write of 2 registers (one float). The stvm server runs behind a
scan host whose program scans every ``--period`` seconds (a real scan over the real image).

Prints requests per second, median and p99 latency per server and workload, and the ratio.
Usage: ``.venv/bin/python bench/modbus.py [--clients 8] [--seconds 3] [--period 0.01]``
"""

from __future__ import annotations

import argparse
import asyncio
import multiprocessing as mp
import statistics
import struct
import time


def _demo_scan(m) -> None:  # noqa: ANN001 - a MemoryImage
    m.words[100] = (m.words[100] + 1) & 0xFFFF
    m.words[200], m.words[201] = m.words[130], m.words[131]


def run_stvm(q: mp.Queue, period: float) -> None:
    from stvm.modbus.host import FunctionTarget, ScanHost
    from stvm.modbus.server import ModbusServer

    host = ScanHost(FunctionTarget(_demo_scan), period_s=period)
    host.start()

    async def main() -> None:
        server = ModbusServer(host)
        addr = await server.start_tcp("127.0.0.1", 0)
        q.put(addr[1])
        await asyncio.Event().wait()

    asyncio.run(main())


def run_pymodbus(q: mp.Queue) -> None:
    import logging
    import socket

    logging.disable(logging.WARNING)
    from pymodbus.server import ModbusTcpServer
    from pymodbus.simulator import DataType, SimData, SimDevice

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    device = SimDevice(0, simdata=(
        [SimData(0, count=256, datatype=DataType.BITS)],
        [SimData(0, count=24, datatype=DataType.BITS)],
        [SimData(0, count=3000, datatype=DataType.REGISTERS)],
        [SimData(0, count=4, datatype=DataType.REGISTERS)]))

    async def main() -> None:
        server = ModbusTcpServer(device, address=("127.0.0.1", port))
        await server.serve_forever(background=True)
        q.put(port)
        await asyncio.Event().wait()

    asyncio.run(main())


READ = struct.pack(">BHH", 3, 0, 10)
WRITE = struct.pack(">BHHBHH", 16, 130, 2, 4, 0x0000, 0x3FC0)


async def _client(port: int, pdu: bytes, stop_at: float, lat: list[float]) -> int:
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    tid = n = 0
    try:
        while time.perf_counter() < stop_at:
            tid = (tid + 1) & 0xFFFF
            t0 = time.perf_counter()
            writer.write(struct.pack(">HHHB", tid, 0, len(pdu) + 1, 1) + pdu)
            head = await reader.readexactly(7)
            body = await reader.readexactly(struct.unpack_from(">H", head, 4)[0] - 1)
            lat.append(time.perf_counter() - t0)
            if body[0] & 0x80 or struct.unpack_from(">H", head)[0] != tid:
                raise RuntimeError(f"bad reply {head!r} {body!r}")
            n += 1
    finally:
        writer.close()
    return n


async def _load(port: int, pdu: bytes, clients: int, seconds: float) -> tuple[float, float, float]:
    lat: list[float] = []
    t0 = time.perf_counter()
    counts = await asyncio.gather(*(_client(port, pdu, t0 + seconds, lat)
                                    for _ in range(clients)))
    elapsed = time.perf_counter() - t0
    lat.sort()
    return (sum(counts) / elapsed, statistics.median(lat) * 1e3,
            lat[min(len(lat) - 1, int(0.99 * len(lat)))] * 1e3)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, default=8)
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--period", type=float, default=0.01, help="PLC scan period (s)")
    args = ap.parse_args()
    ctx = mp.get_context("spawn")
    results: dict[tuple[str, str], tuple[float, float, float]] = {}
    for name, target, extra in (("stvm", run_stvm, (args.period,)), ("pymodbus", run_pymodbus, ())):
        q: mp.Queue = ctx.Queue()
        proc = ctx.Process(target=target, args=(q, *extra), daemon=True)
        proc.start()
        try:
            port = q.get(timeout=30)
            asyncio.run(_load(port, READ, 1, 0.3))  # warm up
            for wname, pdu in (("FC3 read 10", READ), ("FC16 write 2", WRITE)):
                results[(name, wname)] = asyncio.run(_load(port, pdu, args.clients, args.seconds))
        finally:
            proc.terminate()
            proc.join(5)
    print(f"clients={args.clients} seconds={args.seconds} PLC period={args.period * 1e3:g} ms")
    print(f"{'server':<10}{'workload':<15}{'req/s':>10}{'median ms':>11}{'p99 ms':>9}")
    for (name, wname), (rps, med, p99) in results.items():
        print(f"{name:<10}{wname:<15}{rps:>10.0f}{med:>11.3f}{p99:>9.3f}")
    for wname in ("FC3 read 10", "FC16 write 2"):
        ratio = results[("stvm", wname)][0] / results[("pymodbus", wname)][0]
        print(f"stvm/pymodbus throughput, {wname}: {ratio:.2f}")


if __name__ == "__main__":
    main()
