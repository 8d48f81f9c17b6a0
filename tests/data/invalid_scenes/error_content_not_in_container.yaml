# expect: bad-container 6:43 obj2 is a cylinder; content fills a container
# fault: soup poured into a solid cylinder
action: stir
objects:
  tool:  {name: spoon, shape: box, size: [0.012, 0.02, 0.16], held: true, capabilities: [held_tool]}
  obj1:  {name: soup, shape: content, in: obj2}
  obj2:  {name: bowl, shape: cylinder, size: [0.14, 0.06], pose: {pos: [0.52, 0.12]}, capabilities: [container]}
  place: {name: table, shape: table}
