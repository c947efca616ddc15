# A bar whose section starts 30 mm inside a body's contact box (a skin cannot start crushed).
materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850 kg/m^3, yield: 250 MPa}}
sections: {bar: {shape: solid_rectangle, width: 20, height: 20, material: steel}}
nodes: {1: [0.0, 0.0, -150.0], 2: [0.0, 0.0, 150.0], 10: [60.0, 0.0, 0.0], 11: [80.0, 0.0, 0.0]}
members: [{id: 1, nodes: [1, 2], type: beam, section: bar, plastic: false, elements: 1, orientation: [1.0, 0.0, 0.0]}]
fixed: [{nodes: [1, 2], dofs: [x, y, z, rx, ry, rz]}]
rigid_bodies:
  - {name: sled, nodes: [10, 11], mass: 1000 kg, inertia: [1e9, 1e9, 1e9],
     contact: {box: {centre: [70.0, 0.0, 0.0], half_sizes: [100.0, 20.0, 200.0], axes: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]},
               crush: [[0, 0], [10 mm, 1 kN], [100 mm, 10 kN]]}}
initial_velocity: [{nodes: [10, 11], velocity: [0.0, 0.0, 0.0]}]
control: {end_time: 300}
