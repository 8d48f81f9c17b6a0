# expect: empty-file 1:1 no YAML document
# fault: nothing but a comment
