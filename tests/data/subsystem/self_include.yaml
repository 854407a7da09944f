file_format: 1
blocks:
  inner: {type: subsystem, file: self_include.yaml}
