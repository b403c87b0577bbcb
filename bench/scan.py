"""Scan-time benchmark: generated code vs the same logic written by hand in Python.

    python bench/scan.py [--scans N] [--repeat R]

Three reference programs: an arithmetic loop (DINT and REAL), an FB-heavy program (timers and
counters), and one dominated by located-variable access (%MW/%MD/%MF/%M). Each is run through
the whole engine (``plc.scan``: forcing, I/O hooks, statistics, the task loop included) and
compared with a hand-written Python function implementing the same IEC semantics (integer
wrapping, float32 rounding, the library's TON/CTU classes, the same memory image lists), timed
in the same process. The figure is microseconds per scan, the best of ``--repeat`` runs (9),
engine and hand-written runs interleaved so both see the same machine load; the ratio is
engine / hand-written (target: at most 2).
"""

from __future__ import annotations

import argparse
import ctypes
import struct
import time

import stvm
from stvm.stdlib import block_class

ARITH = """
PROGRAM Main
VAR acc : DINT; x : REAL := 1.0; i : INT; k : DINT := 3; END_VAR
FOR i := 1 TO 100 DO
  acc := acc + i * k;
  x := x * 0.999 + 0.1;
END_FOR;
END_PROGRAM
"""


def arith_hand():
    f32 = ctypes.c_float
    st = {"acc": 0, "x": 1.0, "i": 0, "k": 3}

    c999, c01 = f32(0.999).value, f32(0.1).value

    def body():
        acc, x, k = st["acc"], st["x"], st["k"]
        for i in range(1, 101):
            acc = (acc + i * k + 2147483648) % 4294967296 - 2147483648
            x = f32(f32(x * c999).value + c01).value
        st["acc"], st["x"], st["i"] = acc, x, 101
    return body


FBS = """
PROGRAM Main
VAR
  t : ARRAY[1..20] OF TON;
  c : ARRAY[1..10] OF CTU;
  i : INT; n : INT; q : ARRAY[1..20] OF BOOL; cv : ARRAY[1..10] OF INT;
  run : BOOL;
END_VAR
n := n + 1;
run := (n MOD 50) < 40;
FOR i := 1 TO 20 DO
  t[i](IN := run, PT := T#200ms);
  q[i] := t[i].Q;
END_FOR;
FOR i := 1 TO 10 DO
  c[i](CU := q[i], R := NOT run, PV := 1000);
  cv[i] := c[i].CV;
END_FOR;
END_PROGRAM
"""


def fbs_hand(clock):
    TON, CTU = block_class("TON"), block_class("CTU")
    t = [TON() for _ in range(20)]
    c = [CTU() for _ in range(10)]
    q = [False] * 20
    cv = [0] * 10
    st = {"n": 0}

    def body():
        now = clock[0]
        n = st["n"] = (st["n"] + 1 + 32768) % 65536 - 32768
        run = abs(n) % 50 * (1 if n >= 0 else -1) < 40
        for i in range(20):
            tm = t[i]
            tm.IN = run
            tm.PT = 200_000_000
            tm.execute(now)
            q[i] = tm.Q
        for i in range(10):
            ct = c[i]
            ct.CU = q[i]
            ct.R = not run
            ct.PV = 1000
            ct.execute(now)
            cv[i] = ct.CV
    return body


LOCATED = """
PROGRAM Main
VAR
  a AT %MW100 : INT; b AT %MW101 : INT; s AT %MW102 : INT;
  d AT %MD110 : DINT;
  x AT %MF120 : REAL; y AT %MF122 : REAL; z AT %MF124 : REAL;
  m0 AT %M10 : BOOL; m1 AT %M11 : BOOL;
  ai AT %IW1.0 : INT; qo AT %QW1.0 : INT;
END_VAR
a := a + 1;
b := ai / 4;
s := a + b;
d := d + s;
x := INT_TO_REAL(ai) * 0.0024414;
y := y * 0.9 + x * 0.1;
z := y - x;
m0 := x > y;
m1 := m0 AND NOT m1;
qo := REAL_TO_INT(y * 100.0);
IF m1 THEN %MW130 := %MW130 + 1; END_IF;
END_PROGRAM
"""


def located_hand(mem):
    W, M, IW, QW = mem.words, mem.mbits, mem.iwords, mem.qwords
    f32 = ctypes.c_float
    pf, uhh = struct.Struct("<f").pack, struct.Struct("<HH").unpack
    phh, uf = struct.Struct("<HH").pack, struct.Struct("<f").unpack

    def sgn(w):
        return w - 65536 if w > 32767 else w

    c24, c09, c01 = f32(0.0024414).value, f32(0.9).value, f32(0.1).value

    def body():
        W[100] = (W[100] + 1) & 0xFFFF
        ai = sgn(IW[0])
        W[101] = int(ai / 4) & 0xFFFF
        s = sgn(W[100]) + sgn(W[101])
        W[102] = s & 0xFFFF
        s = sgn(W[102])
        d = W[110] | W[111] << 16
        d = (d - (1 << 32) if d >= 1 << 31 else d) + s
        W[110], W[111] = d & 0xFFFF, (d >> 16) & 0xFFFF
        x = f32(float(ai) * c24).value
        W[120], W[121] = uhh(pf(x))
        y = uf(phh(W[122], W[123]))[0]
        y = f32(f32(y * c09).value + f32(x * c01).value).value
        W[122], W[123] = uhh(pf(y))
        W[124], W[125] = uhh(pf(f32(y - x).value))
        M[10] = m0 = x > y
        M[11] = m0 and not M[11]
        QW[0] = round(f32(y * 100.0).value) & 0xFFFF
        if M[11]:
            W[130] = (W[130] + 1) & 0xFFFF
    return body


def _best_pair(engine, hand, n: int, repeat: int) -> tuple[float, float]:
    """Best time per call (us) of each, the runs interleaved (engine, hand, engine, ...) so that
    both see the same machine load."""
    best = [float("inf"), float("inf")]
    for _ in range(repeat):
        for i, fn in enumerate((engine, hand)):
            t0 = time.perf_counter()
            fn(n)
            best[i] = min(best[i], time.perf_counter() - t0)
    return best[0] / n * 1e6, best[1] / n * 1e6


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scans", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=9, help="interleaved runs; the best counts")
    args = ap.parse_args(argv)
    n = args.scans
    print(f"{'program':<10} {'engine us/scan':>15} {'hand us/scan':>13} {'ratio':>7}")
    ratios = {}
    for name, src, make in (("arith", ARITH, "arith"), ("fb-heavy", FBS, "fbs"),
                            ("located", LOCATED, "located")):
        plc = stvm.load_source(src, f"<bench {name}>").start()
        plc.memory["%IW1.0"] = 2048
        clock = [0]
        if make == "arith":
            body = arith_hand()
        elif make == "fbs":
            body = fbs_hand(clock)
        else:
            hand_mem = type(plc.memory)(plc.memory.profile)
            hand_mem["%IW1.0"] = 2048
            body = located_hand(hand_mem)

        def run_hand(k: int, body=body, make=make, clock=clock) -> None:
            if make == "fbs":
                for _ in range(k):
                    body()
                    clock[0] += 10_000_000
            else:
                for _ in range(k):
                    body()

        engine, hand = _best_pair(plc.scan, run_hand, n, args.repeat)
        ratios[name] = engine / hand
        print(f"{name:<10} {engine:>15.2f} {hand:>13.2f} {engine / hand:>7.2f}")
    print("ratios: " + ", ".join(f"{k} {v:.2f}x" for k, v in ratios.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
