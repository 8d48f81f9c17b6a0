# expect: inside-solid 25:13 the spoon's tip would be 3 mm deep inside the floor of bowl (obj2)
# fault: the soup fills 30 % of the bowl, 1.7 cm deep: stir's dip 2 cm below its surface ends in the bowl's
# floor; located at the step, naming stir's position and its line
name: shallow_stir
scene:
  objects:
    spoon:
      shape: box
      size: [0.012, 0.02, 0.16]
      held: true
      grip: 0.025
      mass: 0.05
      friction: 0.3
      capabilities: [held_tool]
    bowl:
      shape: container
      size: [0.14, 0.06]
      wall: 0.004
      pose: {pos: [0.52, 0.12]}
      mass: 0.4
      friction: 0.9
      capabilities: [container]
    soup: {shape: content, in: bowl, fill: 0.3, mass: 0.1}
steps:
  - action: stir
    bind: {tool: spoon, obj1: soup, obj2: bowl, place: table}
