# A hardening curve that starts at 10 MPa for a material whose yield is 250 MPa.
title: t
materials:
  steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa, curve: [[0, 10 MPa], [0.1, 300 MPa]]}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100 mm, 0, 0]}
members:
  - {nodes: [1, 2], type: beam, section: bar, elements: 4}
fixed: [{nodes: [1], dofs: all}]
loads: [{node: 2, force: [0, 0, -1 kN], ramp: 1 ms}]
control: {end_time: 2 ms}
