file_format: 1
blocks:
  src:  {type: stp, final: 1}
  k:    {type: gain, kk: 2}
  int1: {type: integrator}
  c:    {type: constant}
connections:
  - c.y -> int1.x
