# command: replay --controller fmod --params {file} --input {dir}/data/steps_ok.csv --output {out}/out.csv
# expect-exit: 2
# expect-message: {file}:6:1: error: a second YAML document; the file must hold one
Fmax: 20
---
Fmax: 30
