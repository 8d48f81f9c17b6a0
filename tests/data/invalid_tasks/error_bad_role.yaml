# expect: unknown-key 10:12 unknown key 'cap'; valid keys: tool, obj1, obj2, place
# fault: a binding for a role that does not exist
name: four_roles
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: put_on
    bind: {cap: hand, obj1: cup, obj2: bucket, place: table}
