"""secrun.fsm: the machine, the monitor, the executor and its verdicts."""
