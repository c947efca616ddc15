# A rigid body whose contact box starts 10 mm inside a crushable barrier.

nodes: {1: [0, 0, 90]}
rigid_bodies:
  - name: b
    nodes: [1]
    mass: 50
    inertia: [1.0e5, 1.0e5, 1.0e5]
    contact:
      box: {centre: [0, 0, 90], half_sizes: [100, 100, 100]}
      crush: [[0, 0], [5, 20], [50, 60]]
barriers: [{name: hc, point: [0, 0, 0], normal: [0, 0, 1], up: [0, 1, 0], width: 1000, height: 1000, depth: 500, plateau_stress: 0.0003, modulus: 0.01, densification_strain: 0.8}]
control: {end_time: 20, max_dt: 0.01}
output: {history_interval: 0.1, nodes: [1]}
