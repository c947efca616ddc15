# A section wall a nanometre thick (its folding had no solution and no place in the file).
materials: {steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}}
sections: {tube: {shape: rectangle, width: 60 mm, height: 60 mm, thickness: 1e-6 mm, material: steel}}
nodes: {1: [0, 0, 0], 2: [300, 0, 0]}
members: [{id: 1, nodes: [1, 2], type: superbeam, section: tube, orientation: [0, 0, 1]}]
control: {end_time: 1 ms}
