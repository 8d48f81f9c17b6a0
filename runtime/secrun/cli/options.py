"""Option values shared by the commands: whole numbers in ASCII digits, each within its documented range.

``int()`` would take ``+3``, ``3_000``, `` 3 `` and other scripts' digits (``٣``); an option takes 0-9 only.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

#: ``--seed N``: the scene's randomised variant; numpy and MuJoCo take any 32-bit unsigned seed.
SEED_RANGE = (0, 2**32 - 1)
#: ``--retry N``: the bound an action file's own ``retry`` has (secrun.spec.Action).
RETRY_RANGE = (0, 10)
#: ``--jobs N``: worker processes.
JOBS_RANGE = (1, 64)
#: ``secrun batch --n N``: episodes of a batch.
EPISODES_RANGE = (1, 1_000_000)


def whole_number(what: str, low: int, high: int) -> Callable[[str], int]:
    """An argparse ``type`` that takes ``low``..``high`` written in ASCII digits; ``what``: "a seed"."""

    def parse(text: str) -> int:
        wanted = f"give {what}, {low} to {high}"
        if text.startswith("-") and text[1:].isascii() and text[1:].isdigit():
            raise argparse.ArgumentTypeError(f"{text} is negative; {wanted}")
        if not (text.isascii() and text.isdigit()):
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number; {wanted}")
        value = int(text)
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"{value} is out of range; {wanted}")
        return value

    return parse


seed = whole_number("a seed", *SEED_RANGE)
retry = whole_number("a number of re-runs", *RETRY_RANGE)
jobs = whole_number("a whole number of processes", *JOBS_RANGE)
episodes = whole_number("a number of episodes", *EPISODES_RANGE)
