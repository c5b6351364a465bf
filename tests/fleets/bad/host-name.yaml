# expect: :3:18: robots.hunter.host = host2: must be a test-bed host h1..h64 (docs/TESTBED.md)
robots:
  hunter: {host: host2}
