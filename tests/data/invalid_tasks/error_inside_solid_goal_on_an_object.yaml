# expect: inside-solid 10:13 the cup it carries would be 5.0 cm deep inside bucket
# fault: pick_place's goal is where the bucket stands: the cup would be set down on the table there, inside
# the bucket (in MuJoCo it lands on the bucket, never on the table: a postcondition failure in S3)
name: goal_on_the_bucket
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
