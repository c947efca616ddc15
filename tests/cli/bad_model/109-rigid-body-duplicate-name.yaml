# Two rigid bodies of one name: the summary kept one, the history repeated its columns.
nodes: {1: [0, 0, 0], 2: [100, 0, 0], 3: [0, 100, 0], 4: [100, 100, 0]}
rigid_bodies:
  - {name: sled, nodes: [1, 2], mass: 10 kg, inertia: [1000, 1000, 1000]}
  - {name: sled, nodes: [3, 4], mass: 10 kg, inertia: [1000, 1000, 1000]}
control: {end_time: 1 ms}
