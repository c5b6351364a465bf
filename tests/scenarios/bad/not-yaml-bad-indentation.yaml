# expect: :4:12: not valid YAML: illegal map value
version: 1
name: bad
  shadowees: []
