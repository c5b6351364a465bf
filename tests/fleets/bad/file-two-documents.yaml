# expect: :3:1: the file holds more than one YAML document; it must hold exactly one (remove the extra '---')
robots: {}
---
robots: {}
