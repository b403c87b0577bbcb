"""The assembled arm: one factory for both fidelity levels and for batches.

``make_plant("flow" | "hydraulic", config, seed)`` returns an object satisfying ``Plant``
(plant.interface). ``make_batch(level, n, config, seeds)`` returns n instances stepped together
with numpy (state arrays of shape (n, 3)), used by bench/plant.py.
"""

from __future__ import annotations

from collections.abc import Sequence

from plant.config import PlantConfig
from plant.flow_model import FlowPlant
from plant.interface import PlantBase

LEVELS = ("flow", "hydraulic")


def make_plant(level: str = "flow", config: PlantConfig | None = None,
               seed: int = 0) -> PlantBase:
    """A plant of the given fidelity level (see docs/plant.md)."""
    if level == "flow":
        return FlowPlant(config, seed)
    if level == "hydraulic":
        from plant.hydraulic_model import HydraulicPlant
        return HydraulicPlant(config, seed)
    raise ValueError(f"unknown plant level {level!r}; expected one of {LEVELS}")


def make_batch(level: str, n: int, config: PlantConfig | None = None,
               seeds: Sequence[int] | None = None):
    """n plants of one level stepped together; instance k uses seeds[k] (default k)."""
    seeds = list(range(n)) if seeds is None else list(seeds)
    if len(seeds) != n:
        raise ValueError("need one seed per instance")
    if level == "flow":
        from plant.batch import FlowBatch
        return FlowBatch(config, seeds)
    if level == "hydraulic":
        from plant.batch import HydraulicBatch
        return HydraulicBatch(config, seeds)
    raise ValueError(f"unknown plant level {level!r}; expected one of {LEVELS}")
