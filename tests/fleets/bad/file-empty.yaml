# expect: :1:1: the file is empty: expected a map with at least the key robots
