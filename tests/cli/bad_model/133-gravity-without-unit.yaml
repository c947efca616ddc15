# Gravity as a bare 9.81: bare numbers are mm/ms^2, a thousand g.
nodes: {1: [0, 0, 0]}
elements: [{id: 1, type: mass, node: 1, mass: 1 kg}]
gravity: [0, 0, -9.81]
control: {end_time: 1 ms}
