# A spring curve that does not pass through the origin: it would load the nodes at rest.
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements:
  - {id: 1, type: mass, node: 1, mass: 1 kg}
  - {id: 2, type: mass, node: 2, mass: 1 kg}
  - {id: 3, type: spring, nodes: [1, 2], curve: [[0, 3 kN], [5 mm, 5 kN]]}
control: {end_time: 5 ms}
