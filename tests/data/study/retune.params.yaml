blocks:
  p:
    k: [2]
