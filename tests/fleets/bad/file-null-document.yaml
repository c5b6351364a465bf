# expect: :3:1: the document is empty (null): expected a map with at least the key robots
---
