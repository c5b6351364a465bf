# expect: :3:8: not valid YAML: illegal map value
robots:
	hunter: {}
