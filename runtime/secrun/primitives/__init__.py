"""The primitives, one file each: its file model, its behaviour, registered (secrun.spec.primitive).

Every module here but those named with a leading underscore (parts the primitives share) is one primitive,
named as its kind: ``move.py`` registers ``move``. Adding a primitive is adding a file: the spec layer finds
it here (secrun.spec.primitives), so the action schema, validation, the machine and the simulated world
take it up with no other edit. A primitive file imports, at module level, the spec layer only; its
behaviour reaches the simulation through ``lazy_import`` (docs/design.md §2).
"""

from __future__ import annotations

import pkgutil

#: The primitive files of this package (module names, which are their kinds), sorted.
MODULES: tuple[str, ...] = tuple(
    sorted(info.name for info in pkgutil.iter_modules(__path__) if not info.name.startswith("_"))
)

# The models are assembled in the spec layer, which imports each file above: entering through a primitive
# file must load the spec first, so that the registry is complete before anyone reads it.
import secrun.spec  # noqa: E402, F401

__all__ = ("MODULES",)
