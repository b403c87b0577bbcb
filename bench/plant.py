"""How many times faster than real time each plant level runs (one instance and a batch of 100).

The command sequence is one minute of a PLC driving the arm the way the seed's state graph does:
one joint at a time (main valve + one DCV coil), a proportional-valve command that a P-controller
lowers scan by scan, pauses with every valve closed, and the potentiometers read every 150 ms scan.

Run: .venv/bin/python bench/plant.py [--repeat N] [--levels flow hydraulic] [--no-batch]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from plant import make_batch, make_plant  # noqa: E402

SCAN = 0.15
DURATION = 60.0
COILS = ("%QX0.6", "%QX0.7", "%QX0.8", "%QX0.9", "%QX0.11", "%QX0.12")
MOVES = ("%QX0.11", "%QX0.6", "%QX0.9", "%QX0.12", "%QX0.7", "%QX0.8")


def command_sequence() -> list[tuple[dict[str, bool], dict[str, int]]]:
    """Per scan: the digital and analog image the PLC publishes (400 scans = 60 s)."""
    seq = []
    n = round(DURATION / SCAN)
    period = 50  # scans per move cycle: 36 moving (falling command), 14 idle
    for k in range(n):
        cycle, phase = divmod(k, period)
        d = dict.fromkeys(COILS, False)
        if phase < 36:
            d[MOVES[cycle % len(MOVES)]] = True
            d["%QX0.10"] = True
            volts = max(3.1, 4.9 - 0.06 * phase)
        else:
            d["%QX0.10"] = False
            volts = 0.0
        d["%QX0.13"] = cycle % 2 == 1
        seq.append((d, {"%QW1.0": round(volts / 10.0 * 4096)}))
    return seq


def run_single(level: str, seq) -> float:
    plant = make_plant(level, seed=1)
    plant.reset(np.radians([20.0, 0.0, -90.0]))
    t0 = time.perf_counter()
    for digital, analog in seq:
        plant.set_outputs(digital, analog)
        plant.step(SCAN)
        plant.analog_inputs()
    return time.perf_counter() - t0


def run_batch(level: str, seq, n: int) -> float:
    batch = make_batch(level, n, seeds=range(n))
    batch.reset(np.radians([20.0, 0.0, -90.0]))
    t0 = time.perf_counter()
    for digital, analog in seq:
        batch.set_outputs(digital, analog)
        batch.step(SCAN)
        batch.analog_inputs()
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3, help="runs per figure (default 3)")
    ap.add_argument("--batch", type=int, default=100)
    ap.add_argument("--levels", nargs="+", default=["flow", "hydraulic"],
                    choices=["flow", "hydraulic"])
    ap.add_argument("--no-batch", action="store_true", help="single instances only")
    args = ap.parse_args()
    seq = command_sequence()
    print(f"plant benchmark: {DURATION:.0f} s command sequence, {len(seq)} scans of "
          f"{SCAN * 1000:.0f} ms, best (median) of {args.repeat}")
    for level in args.levels:
        walls = sorted(run_single(level, seq) for _ in range(args.repeat))
        wall, med = walls[0], walls[len(walls) // 2]
        print(f"  {level:9s} 1 instance   : {wall * 1000:9.1f} ms wall  "
              f"{DURATION / wall:10.0f}x real time  (median {DURATION / med:.0f}x)")
        if args.no_batch:
            continue
        reps = args.repeat if level == "flow" else 1
        wall_b = min(run_batch(level, seq, args.batch) for _ in range(reps))
        per = wall_b / args.batch
        print(f"  {level:9s} {args.batch} batch    : {wall_b * 1000:9.1f} ms wall  "
              f"{DURATION / per:10.0f}x real time per instance "
              f"({per * 1e6 / len(seq):.1f} us per instance-scan)")


if __name__ == "__main__":
    main()
