# 'control:' with nothing after it: said at the key, not as a key missing at 1:1.
materials:
  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
members:
  - {nodes: [1, 2], type: beam, section: bar, elements: 4}
elements:
  - {type: mass, node: 2, mass: 1 kg}
fixed: [{nodes: [1], dofs: all}]
control:
