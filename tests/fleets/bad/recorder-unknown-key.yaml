# expect: :2:22: recorder.port: unknown key; allowed keys here: host
recorder: {host: h1, port: 7400}
robots: {}
