# expect: 2:1: malformed YAML: unexpected ',' where a document should start
,
