# A second YAML document (here with an unknown key) was silently ignored.
# expect-exit: 2
# expect-message: {file}:7:1: error: a second YAML document; the file must hold one
name: two_documents
duration: 1
---
nmae: x
