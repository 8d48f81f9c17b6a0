"""What a primitive is: one file under ``secrun/primitives/`` holding its file model and its behaviour.

A primitive file defines

- its **file model**, a :class:`PrimitiveModel`: the pydantic model of the item written in a state's output
  list (``{tilt: {angle: 90, toward: obj2}}``), with its field docs, limits and label;
- its **behaviour**, a :class:`Behaviour`: what runs it on the simulated arm, tick by tick;

and ties the two with :func:`register`. The spec layer imports every primitive file for its model (it
builds the action file's schema and its validation from them), so a primitive file must import, at module
level, only the spec layer, pydantic, numpy and the standard library. Its behaviour reaches the simulation
through :func:`lazy_import`, which imports the simulation's module on first use: loading and linting an
action never loads MuJoCo, and the behaviour still reads like code that imported what it calls
(docs/design.md §2, *Primitives*).
"""

from __future__ import annotations

import importlib
from abc import ABC, abstractmethod
from collections.abc import Callable
from types import ModuleType
from typing import TYPE_CHECKING, Any, ClassVar, TypeVar

from secrun.spec.base import Model

if TYPE_CHECKING:
    from secrun.sim.primitives.base import PrimitiveContext


class PrimitiveModel(Model):
    """The file model of a primitive: one output item of a state, as written in the action file."""

    #: The primitive's name: the key of its one-key mapping (``{move: ...}``), or its bare name.
    kind: ClassVar[str]
    #: What runs it (bound by :func:`register`).
    behaviour: ClassVar[type[Behaviour]]

    @property
    def label(self) -> str:
        """What traces and failures call it, e.g. ``move(above_obj1)``."""
        return self.kind

    def anchors(self) -> tuple[str, ...]:
        """The roles (``obj1``, ...) whose objects this item itself names, inline: lint refuses one the action
        leaves unused (``unused-role``). Default: none; a named position is checked where it is defined."""
        return ()

    @classmethod
    def written_as(cls) -> Any:
        """The forms the item's value may take in the file, for the JSON Schema (default: the model's
        mapping). A model whose own validator expands shorthands returns them too (``{move: above_obj1}``),
        or editors and plain jsonschema would reject what secrun accepts."""
        return cls


class Behaviour(ABC):
    """One running primitive. Lifecycle: ``start()`` once, ``step()`` each control tick until ``done``,
    ``stop()`` when it ends or is interrupted. Hooks are no-ops by default except ``step``. A primitive
    that is done without having done its part says why in :attr:`shortfall`.

    The MuJoCo world builds one per primitive of a state's output list, runs them in order, and on every
    control tick calls ``step`` on the running one before it steps the physics. A primitive never steps
    physics itself: it only sets references for the controller.
    """

    #: The spec primitive's label, e.g. ``move(above_obj1)``: what traces and failures name.
    label: str = ""
    #: Why it ended without doing its part, a clause that follows its label (``could not open the hand:
    #: ...``), or "" (it did its part, or has not ended). The world then runs none of the state's later
    #: outputs: they would build on what did not happen.
    shortfall: str = ""

    def __init__(self, ctx: PrimitiveContext) -> None:
        self.ctx = ctx

    def start(self) -> None:  # noqa: B027 (a hook, a no-op by default)
        """Called once before the first step; resolve targets here and raise PrimitiveError early."""

    @abstractmethod
    def step(self) -> None:
        """Advance the primitive by one control period (set controller references)."""

    @property
    @abstractmethod
    def done(self) -> bool:
        """True once the primitive has finished."""

    def stop(self) -> None:  # noqa: B027 (a hook, a no-op by default)
        """Called once when the primitive ends or is interrupted."""


#: Every registered primitive's model, by kind, in the order their files were imported.
_REGISTRY: dict[str, type[PrimitiveModel]] = {}

B = TypeVar("B", bound=type[Behaviour])


def register(model: type[PrimitiveModel]) -> Callable[[B], B]:
    """Decorates a primitive file's behaviour: registers ``model`` under its kind, run by that behaviour.

    Raises:
        ValueError: another model already holds the kind (two files claiming one name).
    """

    def bind(behaviour: B) -> B:
        known = _REGISTRY.get(model.kind)
        if known is not None and known is not model:
            raise ValueError(f"primitive {model.kind!r} is already registered by {known.__module__}")
        model.behaviour = behaviour
        _REGISTRY[model.kind] = model
        return behaviour

    return bind


def registered() -> dict[str, type[PrimitiveModel]]:
    """The registered models by kind (a copy)."""
    return dict(_REGISTRY)


class _LazyModule:
    """A module imported on its first attribute use (and looked up anew on each, so a test may patch it)."""

    def __init__(self, name: str) -> None:
        self._name = name
        self._module: ModuleType | None = None

    def __getattr__(self, attr: str) -> Any:
        if self._module is None:
            self._module = importlib.import_module(self._name)
        return getattr(self._module, attr)

    def __repr__(self) -> str:
        return f"<lazy module {self._name}{'' if self._module is None else ' (imported)'}>"


def lazy_import(name: str) -> Any:
    """The module ``name``, imported when the first of its attributes is used: how a primitive's behaviour
    reaches the simulation without the spec layer, which imports the primitive file, loading it."""
    return _LazyModule(name)


__all__ = ("Behaviour", "PrimitiveModel", "lazy_import", "register", "registered")
