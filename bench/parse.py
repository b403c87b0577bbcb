"""Parse benchmark: prints lines per second for parse-to-AST and the cold start of stvm check.

    .venv/bin/python bench/parse.py [--lines 6000] [--repeat 5]

The program is generated to look like real controller code: function blocks with several VAR
sections, IF/CASE/FOR bodies, FB calls with formal arguments, arithmetic on REALs, located
variables, comments, and an SFC. Figures vary with the machine; nothing here asserts a time.
Both wall-clock and CPU time are printed: on a shared machine the CPU figures are the stable ones.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

FB_TEMPLATE = """\
(* Joint controller {i}: PID on the potentiometer reading, direction valves. *)
FUNCTION_BLOCK JointCtl{i}
VAR_INPUT
    Enable : BOOL;
    Setpoint : REAL := 0.0;
    Raw : INT;   // 12-bit ADC, 0..4095
END_VAR
VAR_OUTPUT
    ValveUp : BOOL;
    ValveDown : BOOL;
    Command : INT;
    Status : WORD := 16#0000;
END_VAR
VAR
    Angle, Error, Integral, Output : REAL;
    Kp : REAL := 5000.0;
    Ti : REAL := 12000.0;
    Ts : TIME := T#150ms;
    Settle : TON;
    History : ARRAY[0..9] OF REAL := [10(0.0)];
    k : INT;
END_VAR
    Angle := INT_TO_REAL(Raw) * 10.0 / 4096.0 * 36.0 - 180.0;
    Error := Setpoint - Angle;
    IF NOT Enable THEN
        Integral := 0.0;
        ValveUp := FALSE;
        ValveDown := FALSE;
        Command := 0;
        RETURN;
    ELSIF ABS(Error) < 0.5 THEN
        Status := Status OR 16#0001;
    ELSE
        Status := Status AND 16#FFFE;
    END_IF;
    Integral := LIMIT(-1000.0, Integral + Error * TIME_TO_REAL(Ts) / Ti, 1000.0);
    Output := Kp * (Error + Integral) / 100.0;
    FOR k := 9 TO 1 BY -1 DO
        History[k] := History[k - 1];
    END_FOR;
    History[0] := Output;
    CASE REAL_TO_INT(Output) OF
        -32768..-1:
            ValveUp := FALSE;
            ValveDown := TRUE;
        0:
            ValveUp := FALSE;
            ValveDown := FALSE;
    ELSE
        ValveUp := TRUE;
        ValveDown := FALSE;
    END_CASE;
    Command := REAL_TO_INT(LIMIT(0.0, ABS(Output), 4095.0));
    Settle(IN := ABS(Error) < 0.5, PT := T#2s);
    IF Settle.Q AND (Status AND 16#0002) = 0 THEN
        Status := Status OR 16#0002;
    END_IF;
END_FUNCTION_BLOCK

"""

PROGRAM_HEAD = """\
PROGRAM Main
VAR
    Start AT %MX57 : BOOL;
    Stop AT %MX59 : BOOL;
END_VAR
VAR
    Cycle : INT;
{instances}
END_VAR
{calls}
INITIAL_STEP Idle:
    ResetAll(N);
END_STEP
STEP Moving:
    Drive(N);
    Watch(L, T#10s);
END_STEP
TRANSITION FROM Idle TO Moving := Start AND NOT Stop;
END_TRANSITION
TRANSITION FROM Moving TO Idle := Stop;
END_TRANSITION
ACTION ResetAll:
    Cycle := 0;
END_ACTION
ACTION Drive:
    Cycle := Cycle + 1;
END_ACTION
ACTION Watch:
    ;
END_ACTION
END_PROGRAM
"""


def generate(min_lines: int) -> str:
    parts = []
    count = 0
    i = 0
    while sum(p.count("\n") for p in parts) < min_lines - 40 - 2 * i:
        parts.append(FB_TEMPLATE.format(i=i))
        i += 1
        count = i
    instances = "\n".join(f"    J{k} : JointCtl{k};" for k in range(count))
    calls = "\n".join(
        f"    J{k}(Enable := Start AND NOT Stop, Setpoint := 10.0, Raw := %IW1.{k % 6});"
        for k in range(count))
    parts.append(PROGRAM_HEAD.format(instances=instances, calls=calls))
    return "".join(parts)


def bench_parse(text: str, repeat: int) -> tuple[float, int]:
    from stvm.syntax import parse

    result = parse(text, "bench.st")  # warm: builds or loads the parser tables
    errors = [d for d in result.diagnostics if d.is_error]
    if errors:
        raise SystemExit(f"generated program has errors: {errors[0].message}")
    times = []
    cpu = []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        parse(text, "bench.st")
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return min(times), min(cpu), text.count("\n")


def bench_cold_check(repeat: int) -> tuple[list[float], list[float]]:
    small = "PROGRAM Hello\nVAR\n    n : INT;\nEND_VAR\n    n := n + 1;\nEND_PROGRAM\n"
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "hello.st")
        Path(path).write_text(small)
        cmd = [sys.executable, "-m", "stvm", "check", path]
        subprocess.run(cmd, check=False, capture_output=True)  # make sure the cache exists
        times = []
        cpu = []
        for _ in range(repeat):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            t0 = time.perf_counter()
            proc = subprocess.run(cmd, check=False, capture_output=True)
            times.append(time.perf_counter() - t0)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu.append(after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime)
            if proc.returncode != 0:
                raise SystemExit(f"stvm check failed: {proc.stdout.decode()} {proc.stderr.decode()}")
    return times, cpu


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--lines", type=int, default=6000)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    text = generate(args.lines)
    best, cpu, lines = bench_parse(text, args.repeat)
    print(f"parse-to-AST: {lines} lines in {best * 1000:.0f} ms wall (best of {args.repeat}) "
          f"= {lines / best:,.0f} lines/s; {cpu * 1000:.0f} ms CPU = {lines / cpu:,.0f} lines/CPU-s")
    t0 = time.perf_counter()
    import stvm.syntax.parser as sp

    sp._state.clear()
    sp.get_parser()
    print(f"parser load (from cache when present): {(time.perf_counter() - t0) * 1000:.0f} ms")
    times, cpu_times = bench_cold_check(args.repeat)
    print(f"cold 'stvm check hello.st': median {statistics.median(times) * 1000:.0f} ms wall, "
          f"min {min(times) * 1000:.0f} ms; CPU (user+sys) median "
          f"{statistics.median(cpu_times) * 1000:.0f} ms over {args.repeat} runs")
    print(f"(load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs: wall figures grow "
          "with other work on the machine, CPU figures much less)")


if __name__ == "__main__":
    main()
