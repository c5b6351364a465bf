# expect: :2:1: not valid YAML: unexpected ',' where a value should start
,
