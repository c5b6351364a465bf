# expect: the top level must be a map with the keys version, name, shadowees, ...; found a scalar
just some words
