# A one-node body with a contact box and no inertia: a corner's moment would have nothing to
# turn.
nodes: {1: [0, 0, 60]}
rigid_bodies:
  - {name: crate, nodes: [1], mass: 100 kg, contact: {box: {centre: [0, 0, 60], half_sizes: [50, 50, 50]}, crush: [[0, 0], [1 mm, 50 kN], [100 mm, 50 kN]]}}
initial_velocity: [{nodes: [1], velocity: [0, 0, -5 m/s]}]
walls: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1]}]
control: {end_time: 50 ms}
