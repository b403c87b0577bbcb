"""Closed-loop simulation: the controller of ``st_src/`` driving the plant of ``plant/``.

``run(SimSetup(...)) -> SimResult`` couples a loaded project and a plant through an
:class:`IoBinding` (data); ``summarize`` and ``format_summary`` report what the run achieved;
``write_plot`` and ``Trace.write_csv`` export it. ``reference`` holds the Python transcriptions
of the controller's arithmetic used as test oracles. ``stvm sim`` is the command-line face.
"""

from stvm.sim.binding import IoBinding, Ports
from stvm.sim.loop import HMI, PHASE_NAMES, ClosedLoop, SimResult, SimSetup, active_step, run
from stvm.sim.summary import Summary, format_summary, summarize
from stvm.sim.trace import Trace

__all__ = [
    "HMI", "PHASE_NAMES", "ClosedLoop", "IoBinding", "Ports", "SimResult", "SimSetup", "Summary",
    "Trace", "active_step", "format_summary", "run", "summarize",
]


def write_plot(trace: Trace, path: str, title: str = "stvm sim") -> None:
    """See :func:`stvm.sim.plot.write_plot` (imported lazily: matplotlib is slow to load)."""
    from stvm.sim.plot import write_plot as _write

    _write(trace, path, title)
