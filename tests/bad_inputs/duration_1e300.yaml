# 1e300 s gave zero samples and an expect that passed.
# expect-exit: 2
# expect-message: {file}:5:11: error: duration: must be <= 3600 (got 1e300)
name: duration_huge
duration: 1e300
