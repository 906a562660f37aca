"""The exporters: a result written for another tool. ``robot`` writes URDF, SDFormat and
MJCF inertials and one-link models, ``mesh`` writes mesh files; the pictures
(``massprop._pictures``) are exporters too.

An exporter takes any result (a :class:`massprop._core.MassProperties`) and never imports
the result class's module, ``massprop._result``: the result class imports the exporters,
for its ``to_urdf`` and ``plot`` methods. The bytes and lines they write are the core's
(``record::robot``, ``record::overlay``, the core's mesh writers), so the Python package
and the JavaScript page write the same.
"""
