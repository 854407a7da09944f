# Named channels: the run's CSV starts with their "# labels:" line.
file_format: 1
t_end: 0.2
blocks:
  attitude: {type: constant, value: [0.1, 0.2, 0.3]}
  demand: {type: step, final: 1}
connections: []
log:
  signals: [attitude.y, demand.y]
  log_dt: 0.1
  labels: {attitude.y: [roll, pitch, yaw], demand.y: demand}
