"""What massprop draws: pictures (``picture``: matplotlib, headless), the software
renderer they shade with (``render``), and the self-contained HTML report (``report``)
with its 3D viewer (``viewer.js``, which the browser page inlines too). The lines over a
mesh and the display mesh are the core's (``massprop::record::overlay``,
``massprop::mesh::display``)."""
