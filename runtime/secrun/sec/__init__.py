"""The sec layer: semantic event chains as values — their forms, how alike two are, chains from actions and
from observed relations (docs/design.md §2; docs/sec.md).

Imports the spec layer and numpy only: nothing of the fsm, sim, report or cli layers, nor of MuJoCo.
"""

from __future__ import annotations

from secrun.sec.action import load_sec, sec_of_action
from secrun.sec.chain import Sec
from secrun.sec.derivative import Derivative, Event
from secrun.sec.observed import Observed, observe
from secrun.sec.pair import Pair
from secrun.sec.similarity import TYPE_SIMILAR, RowMatch, Similarity, similarity, similarity_matrix
from secrun.sec.trace import observed_chain, read_header, read_samples, trace_bindings

__all__ = (
    "TYPE_SIMILAR",
    "Derivative",
    "Event",
    "Observed",
    "Pair",
    "RowMatch",
    "Sec",
    "Similarity",
    "load_sec",
    "observe",
    "observed_chain",
    "read_header",
    "read_samples",
    "sec_of_action",
    "similarity",
    "similarity_matrix",
    "trace_bindings",
)
