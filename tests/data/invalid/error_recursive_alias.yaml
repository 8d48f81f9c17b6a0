# expect: recursive-alias 4:12 infinite
# fault: an alias inside the node it names
name: error_recursive_alias
positions: &loop
  again: *loop
