"""Semantic analysis: the AST becomes a resolved, typed CheckedProgram, or diagnostics.

``analyze(units, AnalysisOptions(profile, strict)) -> Analysis`` is the one entry point
(docs/contracts.md "semantics"); the passes are listed in :mod:`stvm.semantics.analyze`.
"""

from stvm.semantics.analyze import analyze
from stvm.semantics.model import Analysis, AnalysisOptions, CheckedProgram

__all__ = ["Analysis", "AnalysisOptions", "CheckedProgram", "analyze"]
