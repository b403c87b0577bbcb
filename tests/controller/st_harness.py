"""Shared helpers: load one ST POU of st_src/ with a small test harness program around it."""

from __future__ import annotations

from pathlib import Path

ST_SRC = Path(__file__).resolve().parents[2] / "st_src"


def harness(files: list[str], program: str):
    """A started PLC running ``program`` (a PROGRAM Main) over the named st_src files."""
    from stvm.project import load_source

    text = "\n".join((ST_SRC / f).read_text() for f in files) + "\n" + program
    return load_source(text, "harness.st").start()
