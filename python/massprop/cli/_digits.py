"""``--digits``: each number printed to the decimal place of its uncertainty, the larger
of its certified error bound (the arithmetic) and its input sensitivity (the precision
the file stored the coordinates with), and a note saying which of the two limits it."""

from __future__ import annotations

import math
from typing import Any, Optional

from .._result import MassProperties

STORED = {
    "float32": "as float32 (binary STL, glTF, binary PLY float)",
    "float64": "as float64",
    "text": "as printed digits",
}


def meaningful(x: float, uncertainty: float) -> str:
    """``x`` to the decimal place of ``uncertainty``: the last digit printed is the
    first one the uncertainty can change (at least one digit, at most 17)."""
    if uncertainty <= 0.0 or not math.isfinite(x):
        return f"{x:.12g}"  # nothing to round to
    if x == 0.0 or not math.isfinite(uncertainty):
        return "0"
    digits = math.floor(math.log10(abs(x))) - math.floor(math.log10(uncertainty)) + 1
    if digits < 1:
        return f"{x:.1g}"  # not even its first digit is sure
    # trailing zeros are digits too: -0.99999999 known to 1e-5 is -1.0000
    text = f"{x:#.{min(17, digits)}g}"
    mantissa, e, exponent = text.partition("e")
    return mantissa.rstrip(".") + e + exponent


class Uncertainty:
    """The uncertainty of each printed figure of ``p``: error bound and input
    sensitivity combined (the larger), per figure."""

    def __init__(self, p: MassProperties) -> None:
        self.bounds = p.error_bounds
        self.sens = p.input_sensitivity

    def of(self, name: str, index: Any = ()) -> float:
        """Of figure ``name`` (entry ``index`` of an array): the larger of the two."""
        out = 0.0
        for src in (self.bounds, self.sens):
            if src is not None:
                value = getattr(src, name)
                out = max(out, float(value[index]) if index != () else float(value))
        return out

    def radius(self, p: MassProperties, k: int) -> float:
        """Of radius of gyration ``k``: ``δr/r = (δλ/λ + δm/m) / 2``."""
        lam, r = float(p.principal_moments[k]), float(p.radii_of_gyration[k])
        if lam <= 0.0 or p.mass <= 0.0:
            return math.inf
        return 0.5 * r * (self.of("principal_moments", k) / lam + self.of("mass") / p.mass)

    def axis(self, p: MassProperties, k: int) -> float:
        """Of each component of principal axis ``k``: its angle, the certified one plus
        the first-order turn ``‖ΔI‖_F / gap`` the input precision can give it."""
        axes = None if self.bounds is None else self.bounds.principal_axes
        angle = 0.0 if axes is None else float(axes[k])
        if self.sens is not None:
            lam = [float(x) for x in p.principal_moments]
            gap = min(abs(lam[k] - lam[j]) for j in range(3) if j != k)
            tensor = math.sqrt(sum(float(x) ** 2 for x in self.sens.inertia.reshape(-1)))
            angle += tensor / gap if gap > 0.0 else math.inf
        return angle

    def limited_by_input(self) -> Optional[bool]:
        """True when the file's precision, not the arithmetic, limits the volume."""
        if self.sens is None or self.bounds is None:
            return None
        return bool(self.sens.volume > self.bounds.volume)


def note(p: MassProperties) -> list[str]:
    """The lines saying what limits the digits."""
    u = Uncertainty(p)
    out: list[str] = []
    if u.sens is not None:
        how = STORED.get(u.sens.storage or "", "with the precision given")
        out.append(
            f"  input precision    coordinates stored {how}: each known to "
            f"±{u.sens.coordinate:.2g}; volume ±{u.sens.volume:.2g}"
        )
    if u.bounds is not None:
        out.append(
            f"  arithmetic         certified error bound of the volume ±{u.bounds.volume:.2g}"
        )
    limited = u.limited_by_input()
    if limited:
        out.append(
            "  note: the file's own precision, not the arithmetic, limits these results; "
            "the digits printed are those it leaves meaningful"
        )
    elif limited is False:
        out.append("  note: the arithmetic, not the file's precision, limits these results")
    return out
