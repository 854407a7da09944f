# 20,000 continuous states under CVODE's Newton iteration, whose dense
# matrix would need 3.2 GB: refused before the run, naming the cause and
# the solvers that keep no matrix.
file_format: 1
t_end: 1
solver: {type: cvode, method: bdf}
blocks:
  many:  {type: integrator, width: 20000}
  decay: {type: gain, k: -1}
connections:
  - many.y -> decay.u
  - decay.y -> many.u
