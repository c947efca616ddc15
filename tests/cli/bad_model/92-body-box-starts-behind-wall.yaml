# A rigid body whose contact box starts 10 mm into the floor (its skin would start crushed).

nodes: {1: [0, 0, 90]}
rigid_bodies:
  - name: b
    nodes: [1]
    mass: 50
    inertia: [1.0e5, 1.0e5, 1.0e5]
    contact:
      box: {centre: [0, 0, 90], half_sizes: [100, 100, 100]}
      crush: [[0, 0], [5, 20], [50, 60]]

walls: [{name: w, point: [0, 0, 0], normal: [0, 0, 1]}]
control: {end_time: 20}
output: {history_interval: 0.1, nodes: [1]}
