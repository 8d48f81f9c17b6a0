"""The report layer: what a run leaves for people to read.

- ``secrun.report.trace``: JSONL traces of a run, flushed per event.
- ``secrun.report.terminal``: rich tables of a compiled machine.
- ``secrun.report.graph``: the machine and its SEC drawn as SVG / PNG (matplotlib) or Graphviz dot text.

The submodules are imported on use, so reading a trace does not load matplotlib.
"""
