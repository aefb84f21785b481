"""The words a size is said with (``_SIZE_NOUNS``: a later sentence that says one must be read), used by
``reading_state._check_shapes_read``. Session 21 (S3): R2's call-sign and axis-order-label exemptions lived here;
both dropped an avoided place or a hazard's size (V1-3 "Roger. Avoid (3, 3) and Silo Two." flew Silo Two; V1-5
"Keep off 3/4 (x/y) and its neighbours." avoided 1 cell of 9) and are removed: such texts are refused again, as
at a5b226d, until a rule can tell a name from a place the operator must not fly."""

from __future__ import annotations

# the words a size of a hazard is said with ("clearance 2", "a 2 cell buffer", "keep 2 cells from it")
_SIZE_NOUNS = {"clearance", "setback", "buffer", "margin", "berth", "distance", "gap", "cushion", "ring", "standoff",
               "stand-off", "offset", "allowance", "halo", "radius", "cell", "cells", "square", "squares", "metres",
               "meters", "m", "room", "space", "wide", "around", "extending", "extend", "extends", "widen", "widened"}
