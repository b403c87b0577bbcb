"""Plant model of the seed's 3-joint hydraulic manipulator (see docs/plant.md).

Public names: ``make_plant``, ``make_batch``, ``Plant``, ``PlantConfig`` and its groups, and the
``kinematics`` module (``fk``, ``ik``, ``ik_all``, ``jacobian``, trajectories, gripper offset).
"""

from plant import kinematics
from plant.config import (
    ActuationConfig,
    ArmConfig,
    CircuitConfig,
    GeometryConfig,
    GripperConfig,
    IOConfig,
    JointConfig,
    NumericsConfig,
    OilConfig,
    PlantConfig,
    SensorConfig,
    ValveTiming,
)
from plant.interface import Plant, PlantBase
from plant.kinematics import (
    GRIPPER_OFFSET_M,
    IKResult,
    cubic_trajectory,
    fk,
    ik,
    ik_all,
    is_singular,
    jacobian,
    jacobian_det,
    lspb_trajectory,
)
from plant.manipulator import LEVELS, make_batch, make_plant

__all__ = [
    "GRIPPER_OFFSET_M", "LEVELS", "ActuationConfig", "ArmConfig", "CircuitConfig",
    "GeometryConfig", "GripperConfig", "IKResult", "IOConfig", "JointConfig", "NumericsConfig",
    "OilConfig", "Plant", "PlantBase", "PlantConfig", "SensorConfig", "ValveTiming",
    "cubic_trajectory", "fk", "ik", "ik_all", "is_singular", "jacobian", "jacobian_det",
    "kinematics", "lspb_trajectory", "make_batch", "make_plant",
]
