# A task that lints clean but fails in MuJoCo at its first step: pick_place binds the bucket the cup stands
# on as its place, but its goal lies on the table, so the cup is set down on the table, never back on its
# place (a postcondition failure in S3 naming R5 obj1-place), and put_on never runs. The lint cannot tell:
# the chain follows on, and every position lies clear of the objects.
name: onto_the_bucket
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {rests_on: bucket}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support, surface]}
    stand: {shape: box, size: [0.08, 0.08, 0.04], pose: {pos: [0.55, -0.15]}, mass: 0.8, capabilities: [support]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: bucket}
    goal: [0.48, -0.02]
  - action: put_on
    bind: {tool: hand, obj1: cup, obj2: stand, place: table}
