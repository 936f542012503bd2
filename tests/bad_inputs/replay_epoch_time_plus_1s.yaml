# Epoch time stamps: the old relative tolerance (1e-9·|t| = 1.7 s) let this jump through.
# command: replay --controller fmod --params {file} --input {dir}/data/epoch_plus_1s.csv --output {out}/out.csv
# expect-exit: 2
# expect-message: {dir}/data/epoch_plus_1s.csv:4:1: error: t: expected the previous t + Ts
Fmax: 20
