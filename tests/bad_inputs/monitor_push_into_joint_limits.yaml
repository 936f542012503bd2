# A push along the tool axis in a zone too large for the arm's reach drives joint 2 into its
# limit; the TCP then ran at 300-1079 mm/s with dvmax 100 and swung 1.1 m off the axis, status ok.
# expect-exit: 1
# expect-message: joint 2 is at its upper limit (110 deg) and commanded further into it
name: push_into_limits
duration: 20
safety_zone: {limit_mm: 5000}
operator: {F1: [{t: 0.1, force: [0, 0, 10]}]}
