# expect: :2:1: the top level must be a map with the key robots (and optionally coordinator, recorder, discovery_server); found a list ([hunter])
- hunter
