"""The model written back with some inertials replaced, every other byte as it was.

``replace`` puts the computed inertial in place of the authored one (or adds one where
there was none), in the model's own format: URDF ``<inertial>`` with ``origin``,
``mass`` and ``inertia``; SDFormat ``<inertial>`` with ``pose``, ``mass`` and
``inertia``; MJCF ``<inertial pos mass fullinertia>``. ``minimal`` changes only the
tensor's numbers (:func:`nearest_valid`), keeping the mass, the centre of mass and the
inertial frame."""

from __future__ import annotations

import re
import sys
from typing import Optional

import numpy as np

from .._core import MassPropError
from .._export.robot import (
    exact_number,
    exact_numbers,
    mjcf_element,
    sdf_element,
    urdf_element,
)
from .model import Link, Model
from .relocate import relocate
from .rigid import Rigid
from .xmlspan import Span, indent_at, locate


def element(kind: str, r: Rigid, indent: str) -> str:
    """The inertial element of ``r`` (tensor in the link axes, no rotation), its first
    line not indented (it takes the place of an element already indented)."""
    if kind == "urdf":
        return urdf_element(r.mass, r.com, r.inertia, (0.0, 0.0, 0.0), indent).lstrip()
    if kind == "sdf":
        return sdf_element(r.mass, r.com, r.inertia, (0.0, 0.0, 0.0), indent).lstrip()
    return mjcf_element(r.mass, r.com, r.inertia)


class Editor:
    """Collects replacements of a model's text and applies them."""

    def __init__(self, model: Model) -> None:
        self.model = model
        self.spans = locate(model.root, model.text)
        self.edits: list[tuple[int, int, str]] = []
        #: each edit by its span, so that the copies of one element are edited once
        self._at: dict[tuple[int, int], str] = {}

    def _span(self, e: object) -> Span:
        return self.spans[id(e)]

    def _edit(self, link: Link, start: int, end: int, new: str) -> None:
        """One replacement; the same one twice is one (the copies of a body an MJCF
        <replicate> makes share its element), two different ones at one place are
        refused."""
        done = self._at.get((start, end))
        if done is not None:
            if done != new:
                raise MassPropError(
                    f"link '{link.name}' shares its element with another link (a <replicate> copy) whose new inertial differs"
                )
            return
        self._at[(start, end)] = new
        self.edits.append((start, end, new))

    def replace(self, link: Link, r: Rigid) -> None:
        """``link``'s inertial becomes ``r``."""
        text = self.model.text
        a = link.authored
        if a is not None and a.element is not None:
            s = self._span(a.element)
            indent = indent_at(text, s.start)
            self._edit(link, s.start, s.end, element(self.model.kind, r, indent))
            return
        s = self._span(link.element)
        indent = indent_at(text, s.start)
        inner = _child_indent(text, s, indent)
        new = element(self.model.kind, r, inner)
        if s.close == s.end and s.tag_end == s.end:
            # a self-closing <link .../>: open it
            tag = text[s.start : s.end]
            name = link.element.tag
            self._edit(
                link, s.start, s.end, f"{tag[:-2].rstrip()}>\n{inner}{new}\n{indent}</{name}>"
            )
            return
        # first thing inside the element (MJCF wants no order; URDF and SDF take any)
        self._edit(link, s.tag_end, s.tag_end, f"\n{inner}{new}")

    def minimal(self, link: Link, written: np.ndarray) -> None:
        """Only the tensor's numbers of ``link``'s inertial change, to ``written`` (in the
        inertial frame's axes)."""
        a = link.authored
        if a is None or a.element is None:
            raise MassPropError(f"link '{link.name}' has no inertial to change")
        text = self.model.text
        w = written
        if self.model.kind == "urdf":
            inertia = a.element.find("inertia")
            if inertia is None:
                raise MassPropError(f"link '{link.name}' has no <inertia> to change")
            s = self._span(inertia)
            tag = text[s.start : s.tag_end]
            for k, v in zip(
                ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"),
                (w[0, 0], w[0, 1], w[0, 2], w[1, 1], w[1, 2], w[2, 2]),
                strict=True,
            ):
                tag = _set_attr(tag, k, exact_number(v))
            self._edit(link, s.start, s.tag_end, tag)
        elif self.model.kind == "sdf":
            inertia = a.element.find("inertia")
            if inertia is None:
                raise MassPropError(f"link '{link.name}' has no <inertia> to change")
            for k, v in zip(
                ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"),
                (w[0, 0], w[0, 1], w[0, 2], w[1, 1], w[1, 2], w[2, 2]),
                strict=True,
            ):
                e = inertia.find(k)
                if e is None:
                    raise MassPropError(f"link '{link.name}' <inertia> has no <{k}> to change")
                s = self._span(e)
                self._edit(link, s.tag_end, s.close, exact_number(v))
        else:
            s = self._span(a.element)
            tag = text[s.start : s.tag_end]
            if a.layout == "mjcf-full":
                tag = _set_attr(
                    tag,
                    "fullinertia",
                    exact_numbers((w[0, 0], w[1, 1], w[2, 2], w[0, 1], w[0, 2], w[1, 2])),
                )
            else:
                tag = _set_attr(tag, "diaginertia", exact_numbers(np.diag(w)))
            self._edit(link, s.start, s.tag_end, tag)

    def save(self, out: Optional[str]) -> None:
        """Writes the edited text to ``out`` (standard output when None), its relative
        file references rewritten for where it is written (:mod:`.relocate`); raises
        OSError."""
        if out is not None:
            self.edits.extend(
                relocate(
                    self.model.kind,
                    self.model.root,
                    self.model.text,
                    self.spans,  # type: ignore[arg-type]
                    self.model.path,
                    out,
                    _set_attr,
                    self.model.compiler.folders if self.model.compiler is not None else ("", ""),
                )
            )
        text = self.text()
        if out is None:
            sys.stdout.write(text)
            return
        with open(out, "w", encoding="utf-8") as fh:
            fh.write(text)

    def text(self) -> str:
        out = self.model.text
        for a, b, new in sorted(self.edits, key=lambda e: (e[0], e[1]), reverse=True):
            out = out[:a] + new + out[b:]
        return out


def _child_indent(text: str, s: Span, indent: str) -> str:
    m = re.search(r"\n([ \t]*)<", text[s.tag_end : s.close])
    return m.group(1) if m else indent + "  "


def _set_attr(tag: str, name: str, value: str) -> str:
    pattern = re.compile(rf"(\s{name}\s*=\s*)([\"'])(.*?)\2", re.S)
    if pattern.search(tag):
        return pattern.sub(lambda m: f"{m.group(1)}{m.group(2)}{value}{m.group(2)}", tag, count=1)
    end = tag.rstrip("/>").rstrip()
    close = tag[len(end) :]
    return f'{end} {name}="{value}"{close if close.strip() else ">"}'


def nearest_valid(written: np.ndarray) -> tuple[np.ndarray, float]:
    """The valid tensor nearest ``written`` in the Frobenius norm with the same principal
    axes (positive moments, each at most the sum of the other two, with a margin of 1e-9
    of their sum so that rounding keeps it valid), and the relative change
    ‖ΔI‖_F / ‖I‖_F. Found by Dykstra's alternating projections onto the four half-spaces
    (one per inequality) in the space of principal moments, where the Frobenius distance
    is the Euclidean distance of the moments."""
    w = (written + written.T) / 2
    lam, v = np.linalg.eigh(w)
    total = max(float(np.abs(lam).sum()), 1e-300)
    margin = 1e-9 * total
    rows = [np.eye(3)[k] for k in range(3)] + [
        np.array(r, dtype=float) for r in ((1, 1, -1), (1, -1, 1), (-1, 1, 1))
    ]
    x = lam.copy()
    corrections = [np.zeros(3) for _ in rows]
    for _ in range(500):
        before = x.copy()
        for k, a in enumerate(rows):
            y = x + corrections[k]
            gap = float(a @ y) - margin
            x = y - (min(gap, 0.0) / float(a @ a)) * a
            corrections[k] = y - x
        if np.allclose(x, before, rtol=0, atol=1e-15 * total):
            break
    # land just inside: the projections meet the boundary only in the limit
    x = np.maximum(x, margin)
    for _ in range(3):
        s = np.sort(x)
        if s[0] + s[1] - s[2] < margin:
            x = x + (margin - (s[0] + s[1] - s[2])) / 2 * (x != s[2])
    new = v @ np.diag(x) @ v.T
    new = (new + new.T) / 2
    return new, float(np.linalg.norm(new - w)) / max(float(np.linalg.norm(w)), 1e-300)
