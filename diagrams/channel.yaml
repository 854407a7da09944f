# channel.yaml: one attitude channel, exposing its ports
file_format: 1
parameters: {b: 10.6, k: 3, eta: 0.5, omega_o: 40}
inputs:  {r: ctrl.r, y: observer.y, u_applied: observer.u}
outputs: {u: ctrl.u}
blocks:
  ctrl:     {type: smc, sample_time: 0.02, k: "= k", eta: "= eta", b: "= b"}
  observer: {type: leso, omega_o: "= omega_o", b: "= b"}
connections:
  - observer.z -> ctrl.z
