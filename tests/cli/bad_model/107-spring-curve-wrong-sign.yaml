# A spring curve that pushes a stretched spring on (force against elongation with the wrong sign).
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements:
  - {id: 1, type: mass, node: 1, mass: 1 kg}
  - {id: 2, type: mass, node: 2, mass: 1 kg}
  - {id: 3, type: spring, nodes: [1, 2], curve: [[-5 mm, 3 kN], [0, 0], [5 mm, -3 kN]], unloading: nonlinear_elastic}
control: {end_time: 5 ms}
