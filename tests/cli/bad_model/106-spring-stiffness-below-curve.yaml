# A spring whose unloading stiffness is below its curve's slope: loading never reached the curve.
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements:
  - {id: 1, type: mass, node: 1, mass: 1 kg}
  - {id: 2, type: mass, node: 2, mass: 1 kg}
  - {id: 3, type: spring, nodes: [1, 2], stiffness: 1 kN/mm, curve: [[0, 0], [1 mm, 10 kN]]}
fixed: [{nodes: [1], dofs: all}]
initial_velocity: [{nodes: [2], velocity: [-10 m/s, 0, 0]}]
control: {end_time: 5 ms}
