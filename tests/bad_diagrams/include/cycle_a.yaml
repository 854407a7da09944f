# A PD law whose derivative filter is a subsystem (include/cycle_b.yaml).
file_format: 1
parameters: {kp: 0.8, kd: 0.12}
inputs:  {e: p.u, w: filter.w}
outputs: {u: law.y}
blocks:
  p:      {type: gain, k: "= kp"}
  filter: {type: subsystem, file: cycle_b.yaml, parameters: {kd: "= kd"}}
  law:    {type: sum, signs: "+-"}
connections:
  - p.y      -> law.u0
  - filter.y -> law.u1
