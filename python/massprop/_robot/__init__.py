"""Robot descriptions (URDF, SDFormat, MJCF): their links' inertials read, computed from
their geometry, checked against each simulator's rules, diagnosed and written back.

The pieces, each in its own module: :mod:`.rigid` (an inertial as numbers, and the closed
forms of the primitives), :mod:`.model` (what a reader gives), :mod:`.urdf`, :mod:`.sdf`
and :mod:`.mjcf` (the readers), :mod:`.compute` (a link's inertial from its geometry),
:mod:`.rules` (what each simulator does with an inertial), :mod:`.causes` (why an
authored inertial disagrees with the computed one), :mod:`.doctor` (the report) and
:mod:`.write` (the file written back, byte for byte but the inertials).
"""
