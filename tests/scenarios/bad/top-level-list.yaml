# expect: :2:1: the top level must be a map
- version: 1
- name: bad
