"""The ``iec`` profile: byte-offset addressing as in CODESYS, with the same I/O as ``twido``.

%MB0 is byte 0, %MW1 is bytes 2..3, %MD1 is bytes 4..7 (so it overlaps %MW2 and %MW3),
%ML1 is bytes 8..15 and %MX1.3 is bit 3 of byte 1. The same 3000-word array backs it (6000
bytes, little-endian: byte 2i is the low byte of word i). There is no separate bit area, no %K
area and no Twido spelling; the system area %S/%SW is kept as an stvm extension so that the scan
status reads the same in both profiles.
"""

from __future__ import annotations

from stvm.runtime.profiles.spec import IoPoints, ProfileSpec

IEC = ProfileSpec(
    name="iec",
    addressing="byte",
    memory_words=3000,
    memory_sizes=frozenset({"B", "W", "D", "L"}),
    bit_area=None,
    constant_words=0,
    system_bits=128,
    system_words=128,
    io=(
        IoPoints("I", "bit", 0, 24, what="discrete inputs"),
        IoPoints("Q", "bit", 0, 16, what="discrete outputs"),
        IoPoints("I", "word", 1, 4, what="analog inputs"),
        IoPoints("Q", "word", 1, 2, what="analog outputs"),
    ),
    twido_spellings=False,
    description="CODESYS-style byte-offset memory, same I/O as twido",
)
