"""The ``twido`` profile: a TWDLCDE40DRF base with one TM2AMM6HT analog module (the seed's PLC).

Sizes (the Twido manuals could not be consulted; see shared/reference/twido.md §1):
- %MW0..%MW2999: 3000 memory words. The seed's memory table uses up to %MF2156 (words
  2156..2157) and %MW702; 3000 words is the figure recalled for the 40-I/O compact bases.
- %M0..%M255: a separate bit area (the seed uses up to %M244).
- %KW0..%KW255: constants (the seed uses up to %KF244, words 244..245).
- %S0..%S127 and %SW0..%SW127: system bits and words.
- %I0.0..%I0.23 and %Q0.0..%Q0.15: the base controller's 24 inputs and 16 relay outputs.
- %IW1.0..%IW1.3 and %QW1.0..%QW1.1 (Twido also writes %IW0.1.n/%QW0.1.n): the TM2AMM6HT's
  4 analog inputs and 2 analog outputs, raw 0..4095 for 0..10 V.
"""

from __future__ import annotations

from stvm.runtime.profiles.spec import IoPoints, ProfileSpec

TWIDO = ProfileSpec(
    name="twido",
    addressing="word",
    memory_words=3000,
    memory_sizes=frozenset({"W", "D", "F"}),
    bit_area=256,
    constant_words=256,
    system_bits=128,
    system_words=128,
    io=(
        IoPoints("I", "bit", 0, 24, what="base controller discrete inputs"),
        IoPoints("Q", "bit", 0, 16, what="base controller relay outputs"),
        IoPoints("I", "word", 1, 4, twido_prefix=0, what="TM2AMM6HT analog inputs"),
        IoPoints("Q", "word", 1, 2, twido_prefix=0, what="TM2AMM6HT analog outputs"),
    ),
    twido_spellings=True,
    description="Twido TWDLCDE40DRF + TM2AMM6HT, word-indexed memory",
)
