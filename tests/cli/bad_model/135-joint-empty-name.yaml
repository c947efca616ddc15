# A joint with an empty name (its summary entry would be keyed "").
materials: {steel: {E: 210 GPa, density: 7850 kg/m^3, yield: 250 MPa}}
sections: {tube: {shape: rectangle, width: 60 mm, height: 60 mm, thickness: 1.5 mm, material: steel}}
nodes: {1: [-300, 0, 0], 2: [300, 0, 0], 3: [0, 0, 0]}
members:
  - {id: 1, nodes: [1, 3], type: superbeam, section: tube, orientation: [0, 0, 1]}
  - {id: 2, nodes: [3, 2], type: superbeam, section: tube, orientation: [0, 0, 1]}
joints: [{name: '', core: 3, legs: [1, 2]}]
control: {end_time: 1 ms}
