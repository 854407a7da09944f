# A subsystem file that is not a diagram at all: refused where it is named,
# and nothing of what it holds is shown.
file_format: 1
blocks:
  src: {type: constant, value: 1}
  law: {type: subsystem, file: include/not_a_diagram.txt}
connections:
  - src.y -> law.u
