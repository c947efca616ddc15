# Poisson's ratio with an angle unit: a ratio takes none (it was read as 0.3).
materials:
  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa, nu: 0.3 rad}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements: [{type: beam, nodes: [1, 2], section: bar}]
control: {end_time: 1 ms}
