# A spring as a joint's leg: it would lose its arm to the core (a review: it pulled from the
# core node instead of the offset point).
materials: {steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}}
nodes: {1: [0, 0, 0], 9: [30, 0, 0], 10: [30, 300, 0]}
elements: [{id: 50, type: spring, nodes: [9, 10], stiffness: 1}, {type: mass, node: 10, mass: 1}]
joints: [{core: 1, legs: [50]}]
fixed: [{nodes: [1], dofs: all}]
control: {end_time: 50 ms}
