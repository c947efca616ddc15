# Izz above Ixx + Iyy: no mass distribution has these moments of inertia.
nodes: {1: [0, 0, 0], 2: [100, 0, 0]}
rigid_bodies:
  - {name: block, nodes: [1, 2], mass: 10 kg, inertia: [1e5, 1e5, 3e5]}
control: {end_time: 1 ms}
