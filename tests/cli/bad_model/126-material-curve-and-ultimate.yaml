# A hardening curve and the Hollomon law's ultimate and exponent: the curve was used, the others
# silently ignored.
materials:
  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa, ultimate: 400 MPa,
          hardening_exponent: 0.2, curve: [[0, 250 MPa], [0.1, 320 MPa]]}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
elements: [{type: beam, nodes: [1, 2], section: bar}]
control: {end_time: 1 ms}
