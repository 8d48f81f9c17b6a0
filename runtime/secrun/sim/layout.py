"""Where a scene's objects go, as the scene builder reads it: the layout is geometry without physics, in
:mod:`secrun.spec.layout`, so that the checks of ``secrun lint`` read the same poses the builder places."""

from secrun.spec.layout import (
    COVER_CLEARANCE,
    Placement,
    Under,
    cover_misfit,
    draw,
    draw_goal,
    fits_inside,
    footprint,
    half_extents,
    rest_height,
    rest_heights,
    scaled,
)

__all__ = (
    "COVER_CLEARANCE",
    "Placement",
    "Under",
    "cover_misfit",
    "draw",
    "draw_goal",
    "fits_inside",
    "footprint",
    "half_extents",
    "rest_height",
    "rest_heights",
    "scaled",
)
