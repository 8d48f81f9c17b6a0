# expect: not-a-mapping 3:1 not a list
# fault: a list at the top
- name: error_not_a_mapping
- roles: {}
