# expect: :2:19: discovery_server.host: required key is missing
discovery_server: {}
robots: {}
