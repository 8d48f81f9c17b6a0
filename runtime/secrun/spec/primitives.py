"""The primitives an action file may write in a state's output list, assembled from their files.

Each primitive is one file of :mod:`secrun.primitives` holding its file model and its behaviour
(secrun.spec.primitive); this module imports every one of them and builds what the action model
validates against: an output item is either a bare name (``open``, ``grasp``: a primitive whose every field
has a default) or a one-key mapping (``{move: above_obj1}``, ``{grasp: {force: 25}}``).
:func:`primitive_of` turns any item into its primitive's model, which is what the rest of secrun works
with. Nothing here names a primitive: a new file is taken up by the schema, validation and the machine.
"""

from __future__ import annotations

import importlib
from typing import Annotated, Any, Literal, Union

from pydantic import BeforeValidator, Discriminator, Tag, create_model

import secrun.primitives as primitive_files
from secrun.primitives.close import Close
from secrun.primitives.exert import Direction, Exert, Motion
from secrun.primitives.grasp import Grasp
from secrun.primitives.move import CLOSED_SHAPES, Move, Shape, Transit
from secrun.primitives.open import Open
from secrun.primitives.ungrasp import Ungrasp
from secrun.spec.base import Model
from secrun.spec.primitive import PrimitiveModel, registered

# The six primitives of seed 002 are imported above under the names the rest of secrun (and its users) use;
# every file of the package, those six and any other, is imported here for its model.
for _name in primitive_files.MODULES:
    importlib.import_module(f"{primitive_files.__name__}.{_name}")


def _models() -> dict[str, type[PrimitiveModel]]:
    """The registered models by kind, in the order of their files (sorted by name), each file named as
    the kind it registers: a file that registers nothing, or another name, is a mistake caught here."""
    models = registered()
    if sorted(models) != list(primitive_files.MODULES):
        raise RuntimeError(
            f"the primitive files {', '.join(primitive_files.MODULES)} must each register the kind "
            f"they are named after; registered: {', '.join(sorted(models))}"
        )
    return {kind: models[kind] for kind in primitive_files.MODULES}


#: Every primitive's model, by kind, in the order of their files.
MODELS: dict[str, type[PrimitiveModel]] = _models()

#: Every primitive's name.
PRIMITIVE_NAMES: tuple[str, ...] = tuple(MODELS)

#: The primitives that may be written as a bare name: those whose every field has a default.
BARE_NAMES: tuple[str, ...] = tuple(
    kind for kind, model in MODELS.items() if not any(f.is_required() for f in model.model_fields.values())
)

#: Any primitive's model (each file's is a subclass).
Primitive = PrimitiveModel


def _as_is(value: Any) -> Any:
    return value


def _item_model(model: type[PrimitiveModel]) -> type[Model]:
    """The one-key mapping ``{kind: value}`` of a primitive, as a model (``MoveItem``)."""
    annotation: Any = model
    if model.written_as() is not model:
        annotation = Annotated[model, BeforeValidator(_as_is, json_schema_input_type=model.written_as())]
    field = (annotation, model()) if model.kind in BARE_NAMES else (annotation, ...)
    return create_model(  # type: ignore[call-overload,no-any-return]
        f"{model.__name__}Item", __base__=Model, __module__=model.__module__, **{model.kind: field}
    )


#: The one-key mapping of each primitive, by kind.
ITEMS: dict[str, type[Model]] = {kind: _item_model(model) for kind, model in MODELS.items()}


def _item_tag(value: Any) -> str | None:
    """Which kind of output item ``value`` is; None makes pydantic report an unknown primitive."""
    if isinstance(value, str):
        return "bare" if value in BARE_NAMES else None
    if isinstance(value, dict) and len(value) == 1:
        name = next(iter(value))
        return name if name in ITEMS else None
    if isinstance(value, Model):
        return next(iter(type(value).model_fields))
    return None


BareName = Literal[BARE_NAMES]  # type: ignore[valid-type]

OutputItem = Annotated[
    Union[  # noqa: UP007 (the members are only known at run time)
        tuple(
            [Annotated[BareName, Tag("bare")]] + [Annotated[item, Tag(kind)] for kind, item in ITEMS.items()]  # type: ignore[valid-type]
        )
    ],
    Discriminator(
        _item_tag,
        custom_error_type="unknown_primitive",
        custom_error_message="unknown primitive",
    ),
]


def primitive_of(item: str | Model) -> PrimitiveModel:
    """The primitive an output item stands for: ``"grasp"`` -> ``Grasp()``, ``MoveItem`` -> its ``Move``."""
    if isinstance(item, str):
        return MODELS[item]()
    value = getattr(item, next(iter(type(item).model_fields)))
    assert isinstance(value, PrimitiveModel)
    return value


__all__ = (
    "BARE_NAMES",
    "CLOSED_SHAPES",
    "ITEMS",
    "MODELS",
    "PRIMITIVE_NAMES",
    "BareName",
    "Close",
    "Direction",
    "Exert",
    "Grasp",
    "Motion",
    "Move",
    "Open",
    "OutputItem",
    "Primitive",
    "Shape",
    "Transit",
    "Ungrasp",
    "primitive_of",
)
