"""The run as one image: the seed's quantities over time plus a step response per joint.

Left column, shared time axis: true joint angles against their setpoints (joint 3 drawn as
|theta3|, the quantity the PLC controls), the discrete valve commands, the proportional valve's
analog output, and the active state of the graph. Bottom row: for each joint, its first move
(angle against the setpoint from the move's start), the shape of the seed's figures 7.1-7.3.
Matplotlib runs on the Agg backend, so no display is needed.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from stvm.sim.trace import Trace

_MOVE_STEPS = ((5, 6), (12, 13), (19, 20))


def _first_move(tr: Trace, joint: int) -> tuple[np.ndarray, np.ndarray, float] | None:
    step = tr["step"]
    moving = np.isin(step, _MOVE_STEPS[joint])
    if not np.any(moving):
        return None
    start = int(np.argmax(moving))
    # the move ends when the graph passes the joint's "done" state (7, 14, 21)
    done = np.nonzero(step[start:] == (7, 14, 21)[joint])[0]
    end = start + (int(done[0]) if len(done) else len(step) - start - 1)
    stop = min(len(step), end + int(2.0 / max(tr["t_s"][1] - tr["t_s"][0], 1e-9)))
    t = tr["t_s"][max(0, start - 2):stop]
    q = tr[f"q{joint + 1}_deg"][max(0, start - 2):stop]
    sp = float(tr[f"sp{joint + 1}_deg"][end])
    if joint == 2:
        q = np.abs(q)
    return t - tr["t_s"][start], q, sp


def write_plot(tr: Trace, path: str | Path, title: str = "stvm sim") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = tr["t_s"]
    fig = plt.figure(figsize=(12, 11), constrained_layout=True)
    grid = fig.add_gridspec(5, 3, height_ratios=[2.2, 1.4, 1.0, 1.0, 1.6])
    ax_q = fig.add_subplot(grid[0, :])
    ax_v = fig.add_subplot(grid[1, :], sharex=ax_q)
    ax_a = fig.add_subplot(grid[2, :], sharex=ax_q)
    ax_s = fig.add_subplot(grid[3, :], sharex=ax_q)
    colors = ("tab:blue", "tab:orange", "tab:green")
    labels = ("joint 1", "joint 2", "|joint 3|")
    for j in range(3):
        q = tr[f"q{j + 1}_deg"]
        ax_q.plot(t, np.abs(q) if j == 2 else q, color=colors[j], label=f"{labels[j]} (true)")
        ax_q.step(t, tr[f"dis{j + 1}"], where="post", color=colors[j], ls="--", lw=0.9,
                  label=f"{labels[j]} setpoint")
    ax_q.set_ylabel("angle (deg)")
    ax_q.legend(ncol=3, fontsize=8, loc="best")
    ax_q.set_title(title)
    valves = [c for c in tr.columns if c.startswith("%Q") and not c.startswith("%QW")]
    for k, c in enumerate(valves):
        ax_v.step(t, tr[c] * 0.8 + k, where="post", lw=1.0)
    ax_v.set_yticks(range(len(valves)), valves, fontsize=7)
    ax_v.set_ylabel("coils")
    ax_a.step(t, tr["ao_counts"] * 10.0 / 4096.0, where="post", color="tab:red")
    ax_a.set_ylabel("prop. valve (V)")
    ax_s.step(t, tr["step"], where="post", color="black", lw=0.9)
    ax_s.set_ylabel("state")
    ax_s.set_xlabel("time (s)")
    for j in range(3):
        ax = fig.add_subplot(grid[4, j])
        res = _first_move(tr, j)
        if res is not None:
            ts, q, sp = res
            ax.plot(ts, q, color=colors[j])
            ax.axhline(sp, color="grey", ls="--", lw=0.9)
        ax.set_title(f"step response, {labels[j]}", fontsize=9)
        ax.set_xlabel("time from move start (s)")
        ax.set_ylabel("deg")
    fig.savefig(str(path), dpi=90)
    plt.close(fig)
