# A task that lints clean but fails in MuJoCo at its first step: pick_place's goal is where the bucket
# stands, so the cup lands on the bucket, never on the table (a postcondition failure in S3 naming
# R5 obj1-place), and put_on never runs. The lint knows no geometry: the chain follows on.
name: onto_the_bucket
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.55, 0.12]
  - action: put_on
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
