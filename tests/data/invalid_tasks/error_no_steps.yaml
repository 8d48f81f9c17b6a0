# expect: bad-length 7:8 steps: a task has at least one step
# fault: a task with nothing to do
name: idle
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
steps: []
