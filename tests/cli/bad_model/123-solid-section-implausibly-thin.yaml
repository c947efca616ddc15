# A solid section 1e-200 mm wide, as thin walls below 0.001 mm are refused.
materials:
  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}
sections:
  bar: {shape: solid_rectangle, width: 1e-200 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements: [{type: beam, nodes: [1, 2], section: bar}]
control: {end_time: 1 ms}
