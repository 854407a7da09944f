# A subsystem file that is a directory: said so, not "no such file".
file_format: 1
blocks:
  src: {type: constant, value: 1}
  law: {type: subsystem, file: include}
connections:
  - src.y -> law.u
