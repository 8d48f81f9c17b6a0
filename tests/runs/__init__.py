"""secrun.runs: whole runs end to end (every action, task, batch and generated fault suite).

The tests of sim/faults's catalogue are in tests/sim; here the suites generated from it, run and judged.
"""
