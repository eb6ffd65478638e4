eval:
  worlds: 100000
  node_sets: 100000
