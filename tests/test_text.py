"""Numbers as the core writes them into robot descriptions (``format_exact``, the one
definition the Python package and the JavaScript page share): Python's ``repr``, for
every kind of double."""

import random
import struct

from massprop import _core


def test_format_exact_is_pythons_repr():
    rng = random.Random(7)
    xs = [0.0, -0.0, 1.0, -2.5, 100.0, 1e15, 1e16, 1.5e16, 123456789012345678.0, 1e-4, 1e-5]
    xs += [0.00012345, 5e-324, 1.7976931348623157e308, 0.1, 1 / 3, -1e-300, 2.0**60]
    xs += [struct.unpack("<d", struct.pack("<Q", rng.getrandbits(63)))[0] for _ in range(2000)]
    xs += [-x for x in xs]
    for x in xs:
        if x != x:
            continue
        assert _core.format_exact(x) == repr(0.0 if x == 0 else x), x
    assert _core.format_exact(float("inf")) == "inf"
