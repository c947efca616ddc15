# E = 1e-300 GPa: softer than anything a beam stands for (it ran into a stable step of 0).
materials:
  steel: {E: 1e-300 GPa, density: 7850 kg/m^3, yield: 250 MPa}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements: [{type: beam, nodes: [1, 2], section: bar}]
control: {end_time: 1 ms}
