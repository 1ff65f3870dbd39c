# expect: 1:1: the scenario file is empty
