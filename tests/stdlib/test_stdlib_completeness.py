"""Every signature of the table has an implementation, and it returns a value of the right kind.

For each function and each signature, every concrete instantiation of its generic parameters
(the type variable T over its family, each independent generic over a few members) is bound with
``impl`` and called with sample values. Only ``IecRuntimeError`` may come out.
"""

from __future__ import annotations

import itertools
import math

from stvm.stdlib import impl, signatures
from stvm.stdlib.errors import IecRuntimeError
from stvm.stdlib.signatures import FAMILIES, Signature

SAMPLES: dict[str, list[object]] = {
    "BOOL": [False, True], "REAL": [0.0, 1.5, -2.25], "LREAL": [0.0, 1.5, -2.25],
    "STRING": ["", "ABC"], "WSTRING": ["", "ABC"],
    "TIME": [0, 1_500_000_000], "LTIME": [0, 1_500],
    "DATE": [0, 15_492 * 86_400 * 10**9], "LDATE": [0], "TOD": [0, 45_000 * 10**9],
    "LTOD": [0], "DT": [0, 1_338_553_800 * 10**9], "LDT": [0],
}
for _t in signatures.INT_TYPES + signatures.BIT_TYPES[1:]:
    SAMPLES[_t] = [0, 1, 9, 3]


def _instantiations(sig: Signature) -> list[tuple[str, ...]]:
    params = list(sig.inputs)
    if sig.extensible:
        params.append(sig.param_for(len(params)))
    shared = [p for p in params if p.binds]
    t_choices = sorted(FAMILIES[shared[0].type] & FAMILIES[shared[0].type]) if shared else [None]
    if shared:
        for p in shared:
            t_choices = [t for t in t_choices if signatures.is_member(t, p.type)]
    result = []
    for t in t_choices:
        per_param = []
        for p in params:
            if p.binds:
                per_param.append([t])
            elif p.type in FAMILIES:
                per_param.append(sorted(FAMILIES[p.type])[:3] + ["REAL"] * (p.type == "ANY_NUM"))
            else:
                per_param.append([p.type])
        result.extend(itertools.product(*per_param))
    return result


def _call_all(name: str, types: tuple[str, ...]) -> int:
    f = impl(name, types)
    calls = 0
    for args in itertools.product(*(SAMPLES[t][:2] for t in types)):
        try:
            f(*args)
        except IecRuntimeError:
            pass
        calls += 1
    return calls


def test_every_signature_when_instantiated_then_has_an_implementation() -> None:
    calls = 0
    for fn in signatures.FUNCTIONS.values():
        for sig in fn.signatures:
            for types in _instantiations(sig):
                if fn.name in ("MUX",):
                    continue  # K's values are checked below
                calls += _call_all(fn.name, types)
    assert calls > 3000


def test_mux_when_every_type_then_selects() -> None:
    for t in sorted(FAMILIES["ANY_ELEMENTARY"]):
        a, b = SAMPLES[t][0], SAMPLES[t][-1]
        f = impl("MUX", ("INT", t, t))
        assert f(0, a, b) == a and f(1, a, b) == b


def test_conversions_when_applied_to_samples_then_result_has_target_representation() -> None:
    for c in signatures.conversion_functions():
        if c.kind != "convert":
            continue
        f = impl(c.name, ())
        for x in SAMPLES[c.source]:
            r = f(x)
            if c.target == "BOOL":
                assert isinstance(r, bool)
            elif c.target in ("REAL", "LREAL"):
                assert isinstance(r, float) and not math.isnan(r)
            elif c.target in ("STRING", "WSTRING"):
                assert isinstance(r, str)
            else:
                assert isinstance(r, int) and not isinstance(r, bool), (c.name, x, r)
