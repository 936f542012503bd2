# A seed beyond 2^53 is not exact in the double it is read as.
# expect-exit: 2
# expect-message: {file}:6:7: error: seed: must be <= 9007199254740992 (got 1e300)
name: seed_huge
duration: 1
seed: 1e300
