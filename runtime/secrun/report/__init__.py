"""The report layer: what a run leaves for people to read.

- ``secrun.report.trace``: JSONL traces of a run, flushed per event.
- ``secrun.report.terminal``: rich tables of a compiled machine.
- ``secrun.report.graph``: the machine and its SEC drawn as SVG / PNG (matplotlib) or Graphviz dot text.
- ``secrun.report.live``: a run's transitions, retries, faults and failure printed as they happen.
- ``secrun.report.timeline``: a trace read back as a timeline (states, relations, faults, the failure).
- ``secrun.report.plot`` and ``secrun.report.lanes``: that timeline drawn against the chain (``secrun plot``).
- ``secrun.report.coverage``: the tables of failure-injection coverage (``secrun inject``).
- ``secrun.report.video``: a run filmed offscreen (``--record``), ``secrun.report.status`` the text over
  each frame, ``secrun.report.gl`` the OpenGL backend chosen before MuJoCo is imported.

The submodules are imported on use, so reading a trace does not load matplotlib.
"""
