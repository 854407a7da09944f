# A derivative filter that, by mistake, includes the law that includes it.
file_format: 1
parameters: {kd: 0.12}
inputs:  {w: d.u}
outputs: {y: d.y}
blocks:
  d:     {type: gain, k: "= kd"}
  inner: {type: subsystem, file: cycle_a.yaml}
