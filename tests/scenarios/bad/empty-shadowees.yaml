# expect: shadowees = []: must list at least one shadowee
version: 1
name: bad-example
shadowees: []
