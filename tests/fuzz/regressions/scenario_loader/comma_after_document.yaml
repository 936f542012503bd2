{name: t, duration: 1},
