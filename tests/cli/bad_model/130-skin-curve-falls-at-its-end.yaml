# A skin whose crush curve falls at its last point: going on with that slope it reaches no force,
# and the body sank through its own skin.
nodes: {1: [0, 0, 60]}
rigid_bodies:
  - {name: ball, nodes: [1], mass: 100 kg, inertia: [1e6, 1e6, 1e6], contact: {sphere: {centre: [0, 0, 60], radius: 50}, crush: [[0, 0], [1 mm, 50 kN], [2 mm, 30 kN]]}}
initial_velocity: [{nodes: [1], velocity: [0, 0, -5 m/s]}]
walls: [{name: floor, point: [0, 0, 0], normal: [0, 0, 1]}]
control: {end_time: 50 ms}
