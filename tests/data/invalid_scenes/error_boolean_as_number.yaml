# expect: bad-type 9:11 expected a number, got the boolean 'yes'
# fault: yes is a YAML 1.1 boolean, not 1 kg
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    mass: yes
    size: [0.05, 0.08]
    pose: {pos: [0.52, -0.12]}
    capabilities: [graspable]
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
