# expect: :2:1: the top level must be a map with the keys version, name, shadowees, ...; found a scalar (\x89PNG\x1a\x01\x7f\xff\xfeÃ©\xc3(AAAAAAAAAAAAAAAAAAAAAAAAAAAâ€¦)
‰PNGÿþÃ©Ã(AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA
