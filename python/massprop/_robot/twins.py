"""Mirror twins: links whose names say they are each other's mirror image (left ↔
right, ``l_`` ↔ ``r_``), whose geometry mirrors, but whose authored inertials do not
(the cause ``mirror_mismatch``: one side edited, the other forgotten)."""

from __future__ import annotations

import math
import re
from typing import Optional

import numpy as np

from .cause import Cause, vector
from .model import Link
from .rigid import Rigid
from .rules import moments

_SIDES = [("left", "right"), ("Left", "Right"), ("LEFT", "RIGHT")]
_SHORT = re.compile(r"(^|[_\-.])([lr])([_\-.]|$)|(^|[_\-.])([LR])([_\-.]|$)")


def twin_name(name: str) -> Optional[str]:
    """The name of a link's mirror twin (left ↔ right, l_ ↔ r_, _l ↔ _r), if it names one."""
    for a, b in _SIDES:
        if a in name:
            return name.replace(a, b, 1)
        if b in name:
            return name.replace(b, a, 1)
    m = _SHORT.search(name)
    if m:
        i = 2 if m.group(2) else 5
        side = m.group(i)
        other = {"l": "r", "r": "l", "L": "R", "R": "L"}[side]
        return name[: m.start(i)] + other + name[m.end(i) :]
    return None


def mirror_mismatches(
    links: list[Link], computed: dict[str, Rigid]
) -> dict[str, tuple[str, Cause]]:
    """Twins whose geometry mirrors (equal computed mass and principal moments) but
    whose authored inertials do not: link → (its twin, the cause)."""
    by_name = {lk.name: lk for lk in links}
    out = {}
    for lk in links:
        twin = twin_name(lk.name)
        if twin is None or twin not in by_name or lk.name > twin:
            continue
        other = by_name[twin]
        ca, cb = computed.get(lk.name), computed.get(twin)
        if lk.authored is None or other.authored is None or ca is None or cb is None:
            continue
        la, lb = moments(ca.inertia) / ca.mass, moments(cb.inertia) / cb.mass
        if not np.allclose(la, lb, rtol=0.02) or not math.isclose(
            ca.volume or 0, cb.volume or 0, rel_tol=0.02
        ):
            continue  # not twins
        ma, mb = lk.authored.rigid.mass, other.authored.rigid.mass
        pa, pb = moments(lk.authored.rigid.inertia), moments(other.authored.rigid.inertia)
        mass_off = abs(ma - mb) / max(ma, mb) > 0.05
        moments_off = not np.allclose(pa / max(ma, 1e-300), pb / max(mb, 1e-300), rtol=0.1)
        if mass_off or moments_off:
            ev = (
                f"'{lk.name}' and '{twin}' mirror each other (computed principal moments per kg {vector(la)} and {vector(lb)}), "
                f"but their authored inertials differ: mass {ma:.6g} vs {mb:.6g} kg, principal moments {vector(pa)} vs {vector(pb)}"
            )
            out[lk.name] = (twin, Cause("mirror_mismatch", ev))
            out[twin] = (lk.name, Cause("mirror_mismatch", ev))
    return out
