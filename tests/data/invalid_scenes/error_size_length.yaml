# expect: bad-length 6:72 a cylinder takes 2 value(s) [diameter, height], got 3
# fault: a cylinder's size written like a box's
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: cup, shape: cylinder, capabilities: [graspable], size: [0.05, 0.05, 0.08], pose: {pos: [0.52, -0.12]}}
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
