# expect: unknown-action 3:9 no action file
# fault: the scene serves an action that does not exist in actions/
action: juggle
objects:
  tool:  {name: hand, shape: hand}
  place: {name: table, shape: table}
