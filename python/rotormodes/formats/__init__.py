"""Blade data in other programs' formats: the BModes deck (main ``.bmi``
file + section-properties file, as read by BModes and pybmodes) and the
OpenFAST ElastoDyn blade file.

Reading is I/O only: the values are checked, converted to SI and passed to
the :class:`~rotormodes.Blade` constructor and the retention builders.
Every property field the deck carries is used: the c.g., tension-centre and
shear-centre offsets, the axial stiffness (carried; the blade is
inextensible), the inertia twist and the tip mass with its offsets and
inertias (``_deck_fields``). What our model does not represent (products of
inertia of the tip mass, towers and their supports) raises one
:class:`rotormodes.InputError` listing every such field with its file and
line, unless the caller names the fields in ``ignore=`` to drop them
knowingly (``ignore=`` drops any field the same way). Output-only options
(``Echo``, ``modepr``, ``TabDelim``, ``mid_node_tw``) and BModes'
finite-element mesh (``nselt``, ``el_loc``: our blade is discretized by
its mode counts, ``modes=``) carry no property and are not used.

BModes conventions (Bir, NREL/CP-500-39133, 2005; pybmodes' sample decks):
``radius`` is the tip radius and ``hub_rad`` the radius of the blade root,
our attachment; ``sec_loc`` is the span fraction of the flexible length
``radius - hub_rad``; ``flp_iner`` is the mass moment of inertia per length
about the chordwise axis (our ``i_yy``) and ``edge_iner`` about the
flapwise axis (our ``i_zz``); ``hub_conn`` 1 is a cantilevered root and
4 a pinned root (flap and lag slopes free, pitch held).
"""

from __future__ import annotations

from .bmodes import SEC_COLUMNS, BModesDeck, blade_from_bmodes, rotor_from_bmodes
from .bmodes_writer import blade_to_bmodes
from .elastodyn import blade_from_elastodyn

__all__ = [
    "SEC_COLUMNS",
    "BModesDeck",
    "blade_from_bmodes",
    "blade_from_elastodyn",
    "blade_to_bmodes",
    "rotor_from_bmodes",
]
