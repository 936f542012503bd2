# A million seconds ran for about 7 hours with the log growing 5 MB/s.
# expect-exit: 2
# expect-message: {file}:5:11: error: duration: must be <= 3600 (got 1e6)
name: duration_long
duration: 1e6
