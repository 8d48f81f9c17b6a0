"""The base of every file model: unknown keys are errors, models are immutable once loaded."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict


class Model(BaseModel):
    """A model read from a user's file: a misspelt key is an error, not silently ignored."""

    # NaN and infinity describe no physical quantity, and NaN slips through range checks: refuse both.
    model_config = ConfigDict(
        extra="forbid", frozen=True, populate_by_name=False, use_enum_values=False, allow_inf_nan=False
    )
