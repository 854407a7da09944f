# A diagram that is only comments.
# file_format: 1
# blocks: {}
