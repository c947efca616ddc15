# A part with an empty name (its history column would be part__energy_J).
title: t
materials:
  steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100 mm, 0, 0]}
members:
  - {id: 1, nodes: [1, 2], type: beam, section: bar}
parts: {"": [1]}
control: {end_time: 1 ms}
