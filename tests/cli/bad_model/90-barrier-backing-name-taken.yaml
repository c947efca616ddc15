# A wall named as a barrier's backing is reported.
nodes: {1: [0, 0, 0]}
elements: [{type: mass, node: 1, mass: 10 kg}]
walls: [{name: odb_backing, point: [-900, 0, 0], normal: [1, 0, 0]}]
barriers:
  - {name: odb, point: [0, 0, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 1000 mm,
     height: 600 mm, depth: 500 mm, plateau_stress: 1 MPa, modulus: 100 MPa,
     densification_strain: 0.8, footprints: [{nodes: [1], width: 100, height: 100}]}
control: {end_time: 1 ms}
