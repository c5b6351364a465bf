# expect: shadowees: required key is missing
version: 1
name: bad-example
