# A coordinate left empty ('~'): 'got nothing', not 'got a map'.
materials:
  steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}
sections:
  bar: {shape: solid_rectangle, width: 10 mm, height: 10 mm, material: steel}
nodes: {1: [0, 0, 0], 2: [100, ~, 0]}
elements: [{type: beam, nodes: [1, 2], section: bar}]
control: {end_time: 1 ms}
