# A barrier placed 1e300 mm away (its cell indices overflowed).
nodes: {1: [0, 0, 0]}
elements: [{type: mass, node: 1, mass: 10 kg}]
barriers:
  - {name: odb, point: [0, 1e300, 0], normal: [1, 0, 0], up: [0, 0, 1], width: 1000 mm,
     height: 600 mm, depth: 500 mm, plateau_stress: 1 MPa, modulus: 100 MPa,
     densification_strain: 0.8}
control: {end_time: 1 ms}
