# A PD law u = kp e - kd w whose map of inputs is never closed (a YAML syntax error).
file_format: 1
parameters: {kp: 0.8, kd: 0.12}
inputs:  {e: p.u, w: d.u
outputs: {u: law.y}
blocks:
  p:   {type: gain, k: "= kp"}
  d:   {type: gain, k: "= kd"}
  law: {type: sum, signs: "+-"}
connections:
  - p.y -> law.u0
  - d.y -> law.u1
