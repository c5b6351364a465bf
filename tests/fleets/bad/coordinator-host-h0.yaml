# expect: :2:21: coordinator.host = h0: must be a test-bed host h1..h64 (docs/TESTBED.md)
coordinator: {host: h0}
robots: {}
