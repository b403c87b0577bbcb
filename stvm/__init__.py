"""stvm: an IEC 61131-3 Structured Text toolchain and soft PLC.

The pipeline (one package per stage):
``stvm.syntax`` (text -> AST), ``stvm.semantics`` (AST -> typed, resolved program),
``stvm.codegen`` (program -> Python code objects), ``stvm.runtime`` (scan loop, memory image,
SFC, standard library, faults), ``stvm.modbus`` (the Twido register map on the wire).
"""

__version__ = "0.1.0"

from stvm.project import CompileError, Project, load, load_source  # noqa: E402
from stvm.runtime.faults import Fault, PlcFault  # noqa: E402

__all__ = ["CompileError", "Fault", "PlcFault", "Project", "__version__", "load", "load_source"]
