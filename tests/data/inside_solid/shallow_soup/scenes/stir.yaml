# expect: inside-solid stir.yaml:25:3 the spoon's tip would be 3 mm deep inside the floor of bowl (obj2)
# fault: the soup fills 30 % of the bowl, 1.7 cm deep: the spoon's dip 2 cm below its surface ends in the
# bowl's floor (the shipped stir, its scene with less soup)
action: stir
description: A 14 cm bowl of soup on the table; the spoon is gripped near its top, tip 12 cm above the table.
objects:
  tool:
    name: spoon
    shape: box
    size: [0.012, 0.02, 0.16]       # thin along x, 2 cm across the pads, 16 cm long
    held: true
    grip: 0.025                     # pads centred 2.5 cm below its top
    mass: 0.05
    friction: 0.3
    rgba: [0.75, 0.75, 0.8, 1]
    capabilities: [held_tool]
  obj1:
    name: soup
    shape: content
    in: obj2
    fill: 0.3
    mass: 0.25
    rgba: [0.8, 0.5, 0.15, 0.6]
  obj2:
    name: bowl
    shape: container
    size: [0.14, 0.06]              # outer diameter, height [m]
    wall: 0.004
    pose: {pos: [0.52, 0.12]}
    mass: 0.4
    friction: 0.9
    rgba: [0.9, 0.9, 0.85, 1]
    capabilities: [container]
  place: {name: table, shape: table}
randomize:
  obj2: {x: [-0.03, 0.03], y: [-0.03, 0.03], size: [0.95, 1.05]}
