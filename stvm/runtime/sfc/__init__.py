"""The SFC engine: step/transition evolution and action control, driven by callables.

``ChartDef`` (data) -> ``ChartRuntime`` (state, ``scan(now_ns)``). See :mod:`.engine` for the
order of a scan and docs/sfc.md for the user-facing description.
"""

from stvm.runtime.sfc.engine import ChartRuntime, run_table
from stvm.runtime.sfc.model import (
    QUALIFIERS,
    TIMED_QUALIFIERS,
    ActionDef,
    Association,
    ChartDef,
    ChartError,
    StepDef,
    TransitionDef,
)

__all__ = [
    "QUALIFIERS", "TIMED_QUALIFIERS", "ActionDef", "Association", "ChartDef", "ChartError",
    "ChartRuntime", "StepDef", "TransitionDef", "run_table",
]
