# expect: :2:1: the document is empty (null)
~
