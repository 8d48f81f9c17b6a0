"""robots/: each robot's and hand's description checked against its model."""
