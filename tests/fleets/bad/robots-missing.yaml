# expect: :2:1: robots: required key is missing
coordinator: {host: h1}
