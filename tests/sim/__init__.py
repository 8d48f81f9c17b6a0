"""secrun.sim: the MuJoCo world (robot, controller, IK, primitives, scenes, sensing) and its faults."""
