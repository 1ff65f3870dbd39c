# expect: 3:1: malformed YAML: unexpected ',' where a document should start

,name: x
