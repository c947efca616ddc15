# A body held in all translations, met by a wall that moves into it.
nodes: {1: [0, 0, 100]}
rigid_bodies:
  - {name: anvil, nodes: [1], mass: 100 kg, inertia: [1e6, 1e6, 1e6], fixed: all, contact: {box: {centre: [0, 0, 100], half_sizes: [50, 50, 50]}, crush: [[0, 0], [1 mm, 50 kN], [100 mm, 50 kN]]}}
walls: [{name: ram, point: [0, 0, 0], normal: [0, 0, 1], velocity: [0, 0, 1 m/s]}]
control: {end_time: 50 ms}
