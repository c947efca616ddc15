# An initial velocity far beyond any crash (its kinetic energy would overflow).
nodes: {1: [0, 0, 0]}
elements: [{type: mass, node: 1, mass: 1 kg}]
initial_velocity: [{nodes: [1], velocity: [-1e200 m/s, 0, 0]}]
control: {end_time: 1 ms}
