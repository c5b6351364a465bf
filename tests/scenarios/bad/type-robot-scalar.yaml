# expect: shadowees[0] = prey: must be a map (a shadowee), not a scalar
version: 1
name: bad-example
shadowees: [prey]
