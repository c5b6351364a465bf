# expect: :2:1: not valid YAML
@ÿþ}{][ ‰PNG

