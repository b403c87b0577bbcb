"""Diagnostics as data: every stage returns :class:`Diagnostic` records; only ``render`` formats them."""

from stvm.diagnostics.codes import ALL_CODES, Code, lookup
from stvm.diagnostics.diagnostic import Diagnostic, Label, Severity, has_errors

__all__ = ["ALL_CODES", "Code", "Diagnostic", "Label", "Severity", "has_errors", "lookup"]
